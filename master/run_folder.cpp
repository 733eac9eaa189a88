#include "master/run_folder.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>

#include "common/util/digest.h"
#include "common/util/json_file.h"
#include "master/run_state.h"

namespace bipedevo {

FolderLock::FolderLock(const std::filesystem::path& folder) {
  std::error_code error;
  std::filesystem::create_directories(folder, error);
  if (error) throw std::runtime_error("cannot create output folder " + folder.string() + ": " + error.message());
  const std::filesystem::path path = folder / ".lock";
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw std::runtime_error("output folder " + folder.string() + " is not writable: " + std::strerror(errno));
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    ::close(fd_);
    fd_ = -1;
    throw std::runtime_error("output folder " + folder.string() + " is in use by another master");
  }
}

FolderLock::~FolderLock() {
  if (fd_ >= 0) ::close(fd_);
}

RunFolder::RunFolder(const MasterConfig& config, std::initializer_list<const char*> subfolders,
                     std::initializer_list<const char*> run_marks)
    : lock_(config.out), path_(config.out) {
  std::error_code error;
  for (const char* subfolder : subfolders) {
    std::filesystem::create_directories(path_ / subfolder, error);
    if (error) throw std::runtime_error("cannot create output folder " + path_.string() + ": " + error.message());
  }
  const std::filesystem::path probe = path_ / ".write-test";
  if (!std::ofstream(probe)) throw std::runtime_error("output folder " + path_.string() + " is not writable");
  std::filesystem::remove(probe, error);
  if (!config.resume) {
    for (const char* mark : run_marks) {
      if (std::filesystem::exists(path_ / mark)) {
        throw std::invalid_argument("output folder " + path_.string() + " already holds a run (" + mark +
                                    "); use --resume or another --out");
      }
    }
  }
}

void RunFolder::write_config(const MasterConfig& config) const {
  write_file_atomically(path_ / "config.json", to_json(config).dump(2) + "\n");
}

void RunFolder::refuse_another_configuration(const MasterConfig& config, const std::string& what) const {
  if (!config.resume) return;
  const nlohmann::json recorded = read_json_file(path_ / "config.json");
  if (recorded.value("results_fingerprint", "") != results_fingerprint(config)) {
    throw std::invalid_argument("cannot resume " + path_.string() + ": it was made under another configuration; use the same " +
                                what);
  }
}

void save_sealed_checkpoint(const std::filesystem::path& path, const nlohmann::json& state) {
  // The state formatted once: the file is what nlohmann would print for {"digest", "state"} (keys
  // in order), without formatting the state a second time.
  const std::string text = state.dump();
  write_file_atomically(path, "{\"digest\":\"" + digest_hex(text) + "\",\"state\":" + text + "}\n");
}

nlohmann::json load_sealed_checkpoint(const std::filesystem::path& path, const std::string& fingerprint,
                                      const std::string& what) {
  nlohmann::json file = read_json_file(path);
  try {
    nlohmann::json& state = file.at("state");
    if (file.at("digest").get<std::string>() != digest_hex(state.dump())) {
      throw std::runtime_error(path.string() + " is corrupt (its digest does not match its content)");
    }
    const std::string recorded = state.at("fingerprint").get<std::string>();
    if (recorded != fingerprint) {
      throw std::invalid_argument("cannot resume " + path.parent_path().string() +
                                  ": its checkpoint was made under another " + what + " (fingerprint " + recorded +
                                  ", now " + fingerprint + ")");
    }
    return std::move(state);
  } catch (const nlohmann::json::exception& error) {
    throw std::runtime_error(path.string() + ": " + error.what());
  }
}

}  // namespace bipedevo
