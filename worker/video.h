// --video: the replay page rendered headless, frame by frame, by Debian's Chromium (driven by
// playwright-core, viewer/render_video.mjs) and encoded by ffmpeg: no display, no X server.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>

namespace bipedevo {

struct VideoOptions {
  std::string size = "640x360";  // WIDTHxHEIGHT
  int fps = 25;                  // frames per second of simulated time
  // Throws std::invalid_argument naming the problem (size, rate, or not .mp4 / .gif).
  void validate(const std::filesystem::path& out) const;
};

// Frames in a video of `steps` steps of `time_step_s`: one per 1/fps s of simulated time.
[[nodiscard]] std::size_t video_frames(std::size_t steps, double time_step_s, int fps);

// Renders `replay_html` to `out`. Throws std::runtime_error with the renderer's message.
void render_video(const std::string& replay_html, const std::filesystem::path& out, const VideoOptions& options,
                  std::size_t steps, double time_step_s);

}  // namespace bipedevo
