// Browsing a folder of runs (bipedevo-dashboard --runs DIR): which folders under it are runs, what
// each one's files say, and the one way a request's path becomes a folder inside it.
#pragma once

#include <filesystem>
#include <string_view>

#include <nlohmann/json.hpp>

namespace bipedevo {

// How deep under DIR run folders are looked for.
inline constexpr int kRunSearchDepth = 5;

// The run folder a request names by its RELATIVE path under ROOT ("." is ROOT itself). Throws
// std::invalid_argument naming what is refused: an empty or absolute path, a "." or ".." part
// (beyond a lone "."), a symbolic link anywhere on the way, anything resolving outside ROOT, or a
// folder that is not a run (no stats.csv nor qd.csv).
std::filesystem::path run_folder_under(const std::filesystem::path& root, std::string_view relative);

// The file NAME of the run folder RUN; std::invalid_argument if it is a symbolic link.
std::filesystem::path run_file(const std::filesystem::path& run, const std::filesystem::path& name);

// Every run folder under ROOT (ROOT included; symbolic links not followed; not looked for inside a
// run, nor deeper than kRunSearchDepth), sorted by path: [{path (relative to ROOT), kind ("ga",
// "islands", "map-elites"), controller, seed, rows, best, finished (best.json written)}].
nlohmann::json list_runs(const std::filesystem::path& root);

// A CSV file of numbers as columns, {name: [value or null]}, in the header's order; a last line
// being written (fewer fields than the header) is left out.
nlohmann::json csv_columns(const std::filesystem::path& path);

// What the page draws of one run: {path, kind, finished, columns (stats.csv's or qd.csv's),
// generations (the numbers of the generations whose best is kept), archive (a MAP-Elites run's,
// without genes, or null)}.
nlohmann::json run_view(const std::filesystem::path& root, const std::filesystem::path& run);

}  // namespace bipedevo
