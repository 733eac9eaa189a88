// What every run's output folder shares, whatever searches: the lock that keeps a second
// master out, the refusal to start afresh over a run, config.json, and the digest-sealed
// checkpoint of a search whose state is JSON.
#pragma once

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "master/master_config.h"

namespace bipedevo {

// An exclusive lock on the output folder (flock on DIR/.lock), held while the run lives, so
// that two masters never write one folder. Throws std::runtime_error if another holds it.
class FolderLock {
 public:
  explicit FolderLock(const std::filesystem::path& folder);
  ~FolderLock();
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

 private:
  int fd_ = -1;
};

// A run's folder, locked and ready: created (with `subfolders`) and writable; a fresh run
// refuses one that already holds a run (any of `run_marks` exists: checkpoint.json by default),
// a resume is let through (its checks are the search's). Throws std::runtime_error /
// std::invalid_argument with the reason.
class RunFolder {
 public:
  RunFolder(const MasterConfig& config, std::initializer_list<const char*> subfolders,
            std::initializer_list<const char*> run_marks = {"checkpoint.json"});
  [[nodiscard]] const std::filesystem::path& path() const { return path_; }
  // config.json: once a resume's checks have passed, so that a refused one leaves the file.
  void write_config(const MasterConfig& config) const;
  // For a run whose parts keep their own checkpoints (islands): a resume refuses a config.json
  // recorded under another configuration (`what` names what counts). Nothing on a fresh run.
  void refuse_another_configuration(const MasterConfig& config, const std::string& what) const;

 private:
  FolderLock lock_;
  std::filesystem::path path_;
};

// A checkpoint whose state is one JSON object, sealed with its digest: {"digest", "state"}.
// save is atomic (write, fsync, rename); load throws std::runtime_error naming the file when it
// is missing, truncated or corrupt, and std::invalid_argument when its "fingerprint" is not
// `fingerprint` (made under another configuration; `what` names what counts, e.g.
// "configuration or archive shape").
void save_sealed_checkpoint(const std::filesystem::path& path, const nlohmann::json& state);
[[nodiscard]] nlohmann::json load_sealed_checkpoint(const std::filesystem::path& path, const std::string& fingerprint,
                                                    const std::string& what = "configuration");

}  // namespace bipedevo
