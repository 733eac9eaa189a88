// Reading JSON files and writing files so that a crash never leaves one half-written.
#pragma once

#include <filesystem>
#include <string>

#include <nlohmann/json_fwd.hpp>

namespace bipedevo {

// Throws std::runtime_error naming the path: missing, unreadable, or not valid JSON.
nlohmann::json read_json_file(const std::filesystem::path& path);

// Writes `content` to a temporary file beside `path`, fsyncs it, renames it over `path` and
// fsyncs the folder. Throws std::runtime_error naming the path on any failure.
void write_file_atomically(const std::filesystem::path& path, const std::string& content);

}  // namespace bipedevo
