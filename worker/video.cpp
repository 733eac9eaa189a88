#include "worker/video.h"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <regex>
#include <stdexcept>
#include <vector>

#include "common/util/json_file.h"

extern char** environ;

namespace bipedevo {
namespace {

struct Size {
  int width = 0, height = 0;
};

Size parse_size(const std::string& text) {
  static const std::regex pattern(R"(([0-9]{2,4})x([0-9]{2,4}))");
  std::smatch match;
  if (!std::regex_match(text, match, pattern)) {
    throw std::invalid_argument("--video-size must be WIDTHxHEIGHT (e.g. 640x360), got '" + text + "'");
  }
  const Size size{std::stoi(match[1]), std::stoi(match[2])};
  if (size.width < 64 || size.height < 64 || size.width > 3840 || size.height > 2160 || size.width % 2 != 0 ||
      size.height % 2 != 0) {
    throw std::invalid_argument("--video-size must be even, from 64x64 to 3840x2160, got '" + text + "'");
  }
  return size;
}

// A temporary folder, removed with everything in it when this goes.
struct TempDir {
  std::filesystem::path path;
  TempDir() {
    std::string pattern = (std::filesystem::temp_directory_path() / "bipedevo-video-XXXXXX").string();
    if (::mkdtemp(pattern.data()) == nullptr) throw std::runtime_error(std::string("cannot make a temporary folder: ") + std::strerror(errno));
    path = pattern;
  }
  ~TempDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path, ignored);
  }
};

}  // namespace

void VideoOptions::validate(const std::filesystem::path& out) const {
  parse_size(size);
  if (fps < 1 || fps > 60) throw std::invalid_argument("--video-fps must be in [1, 60], got " + std::to_string(fps));
  const std::string extension = out.extension().string();
  if (extension != ".mp4" && extension != ".gif") {
    throw std::invalid_argument("--video must name a .mp4 or .gif file, got '" + out.string() + "'");
  }
}

std::size_t video_frames(std::size_t steps, double time_step_s, int fps) {
  const double seconds = static_cast<double>(steps) * time_step_s;
  return std::max<std::size_t>(1, static_cast<std::size_t>(std::llround(seconds * fps)));
}

void render_video(const std::string& replay_html, const std::filesystem::path& out, const VideoOptions& options,
                  std::size_t steps, double time_step_s) {
  const Size size = parse_size(options.size);
  const std::filesystem::path script = std::filesystem::path(BIPEDEVO_VIEWER_DIR) / "render_video.mjs";
  if (!std::filesystem::exists(script)) throw std::runtime_error("--video needs " + script.string() + " (the source tree's viewer/)");
  TempDir temp;
  const std::filesystem::path page = temp.path / "replay.html";
  write_file_atomically(page, replay_html);
  std::vector<std::string> args = {"node",
                                   script.string(),
                                   "--page", page.string(),
                                   "--out", std::filesystem::absolute(out).string(),
                                   "--width", std::to_string(size.width),
                                   "--height", std::to_string(size.height),
                                   "--fps", std::to_string(options.fps),
                                   "--frames", std::to_string(video_frames(steps, time_step_s, options.fps)),
                                   "--time-step", std::to_string(time_step_s)};
  std::vector<char*> argv;
  for (std::string& arg : args) argv.push_back(arg.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  if (const int error = ::posix_spawnp(&pid, "node", nullptr, nullptr, argv.data(), environ); error != 0) {
    throw std::runtime_error(std::string("--video: cannot start node: ") + std::strerror(error));
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    throw std::runtime_error("--video: rendering " + out.string() + " failed (see the renderer's message above)");
  }
}

}  // namespace bipedevo
