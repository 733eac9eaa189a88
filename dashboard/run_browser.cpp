#include "dashboard/run_browser.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/util/json_file.h"

namespace bipedevo {
namespace {

namespace fs = std::filesystem;

// A run's own sub-folders, never searched for runs.
constexpr std::array<std::string_view, 4> kRunParts = {"generations", "elites", "islands", "migrations"};

bool is_plain_file(const fs::path& path) {
  std::error_code error;
  return fs::symlink_status(path, error).type() == fs::file_type::regular;
}

bool is_run(const fs::path& folder) {
  return is_plain_file(folder / "stats.csv") || is_plain_file(folder / "qd.csv");
}

// True when PATH is ROOT or inside it, both canonical.
bool inside(const fs::path& root, const fs::path& path) {
  const auto [end, _] = std::mismatch(root.begin(), root.end(), path.begin(), path.end());
  return end == root.end();
}

std::string kind_of(const fs::path& run) {
  if (is_plain_file(run / "qd.csv")) return "map-elites";
  if (is_plain_file(run / "cmaes.csv")) return "cmaes";
  std::error_code error;
  if (fs::symlink_status(run / "islands", error).type() == fs::file_type::directory) return "islands";
  return "ga";
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> fields;
  std::istringstream in(line);
  for (std::string field; std::getline(in, field, ',');) fields.push_back(field);
  if (!line.empty() && line.back() == ',') fields.emplace_back();
  return fields;
}

nlohmann::json number_of(const std::string& text) {
  double value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size() || text.empty()) return nullptr;
  return value;
}

// The controller and seed a run records: config.json's, else its best.json's controller.
void describe(const fs::path& run, nlohmann::json& row) {
  row["controller"] = nullptr;
  row["seed"] = nullptr;
  try {
    if (is_plain_file(run / "config.json")) {
      const nlohmann::json config = read_json_file(run / "config.json");
      if (config.contains("controller")) row["controller"] = config["controller"];
      for (const char* section : {"ga", "map_elites"}) {
        if (config.contains(section) && config[section].contains("seed")) row["seed"] = config[section]["seed"];
      }
    }
    if (row["controller"].is_null() && is_plain_file(run / "best.json")) {
      const nlohmann::json best = read_json_file(run / "best.json");
      if (best.contains("controller")) row["controller"] = best["controller"];
    }
  } catch (const std::exception&) {
    // A file being written, or not JSON: the row says nothing of it.
  }
}

}  // namespace

fs::path run_folder_under(const fs::path& root, std::string_view relative) {
  if (relative.empty()) throw std::invalid_argument("no run named (?path= is empty)");
  if (relative.find('\0') != std::string_view::npos) throw std::invalid_argument("a run's path holds no NUL");
  const fs::path asked{std::string(relative)};
  if (asked.is_absolute() || relative.front() == '/' || relative.front() == '\\') {
    throw std::invalid_argument("a run is named by its path relative to the runs folder, not an absolute one");
  }
  fs::path folder = root;
  if (relative != ".") {
    for (const fs::path& part : asked) {
      if (part == "." || part == "..") throw std::invalid_argument("a run's path may not hold '.' or '..'");
      if (part.empty()) continue;
      folder /= part;
      std::error_code error;
      const fs::file_status status = fs::symlink_status(folder, error);
      if (status.type() == fs::file_type::symlink) {
        throw std::invalid_argument("'" + std::string(relative) + "' goes through a symbolic link: refused");
      }
      if (status.type() != fs::file_type::directory) throw std::invalid_argument("no run folder '" + std::string(relative) + "'");
    }
  }
  std::error_code error;
  const fs::path real_root = fs::canonical(root, error);
  const fs::path real = fs::canonical(folder, error);
  if (error || !inside(real_root, real)) throw std::invalid_argument("'" + std::string(relative) + "' is outside the runs folder");
  if (!is_run(real)) throw std::invalid_argument("'" + std::string(relative) + "' is not a run folder (no stats.csv nor qd.csv)");
  return real;
}

fs::path run_file(const fs::path& run, const fs::path& name) {
  const fs::path path = run / name;
  std::error_code error;
  if (fs::symlink_status(path, error).type() == fs::file_type::symlink) {
    throw std::invalid_argument(name.string() + " is a symbolic link: refused");
  }
  return path;
}

nlohmann::json csv_columns(const fs::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path.string());
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> names = split(line);
  std::vector<nlohmann::json> columns(names.size(), nlohmann::json::array());
  while (std::getline(in, line)) {
    const std::vector<std::string> fields = split(line);
    if (fields.size() != names.size()) continue;  // a row being written
    for (std::size_t k = 0; k < names.size(); ++k) columns[k].push_back(number_of(fields[k]));
  }
  nlohmann::json out = nlohmann::json::object();
  for (std::size_t k = 0; k < names.size(); ++k) out[names[k]] = std::move(columns[k]);
  return out;
}

nlohmann::json list_runs(const fs::path& root) {
  nlohmann::json runs = nlohmann::json::array();
  std::error_code error;
  const fs::path real_root = fs::canonical(root, error);
  if (error) throw std::runtime_error("cannot read the runs folder " + root.string() + ": " + error.message());
  std::vector<fs::path> found;
  if (is_run(real_root)) found.push_back(real_root);
  for (auto it = fs::recursive_directory_iterator(real_root, fs::directory_options::skip_permission_denied, error);
       !error && it != fs::recursive_directory_iterator(); it.increment(error)) {
    if (it->is_symlink() || !it->is_directory()) {
      if (it->is_symlink()) it.disable_recursion_pending();
      continue;
    }
    const std::string name = it->path().filename().string();
    // A run's own folders are parts of it; an island pool (islands of a search, no migration:
    // islands.csv and no stats.csv at its top) is no run itself, so its islands are listed as runs.
    const bool part = std::find(kRunParts.begin(), kRunParts.end(), name) != kRunParts.end() &&
                      is_run(it->path().parent_path());
    if (part || is_run(it->path()) || it.depth() + 1 >= kRunSearchDepth) it.disable_recursion_pending();
    if (!part && is_run(it->path())) found.push_back(it->path());
  }
  std::sort(found.begin(), found.end());
  for (const fs::path& run : found) {
    const std::string kind = kind_of(run);
    nlohmann::json row = {{"path", run == real_root ? "." : fs::relative(run, real_root).generic_string()},
                          {"kind", kind},
                          {"finished", is_plain_file(run / "best.json")},
                          {"rows", 0},
                          {"best", nullptr}};
    describe(run, row);
    try {
      const nlohmann::json columns = csv_columns(run / (kind == "map-elites" ? "qd.csv" : "stats.csv"));
      if (columns.contains("best")) {
        row["rows"] = columns["best"].size();
        for (const nlohmann::json& best : columns["best"]) {
          if (best.is_number() && (row["best"].is_null() || best.get<double>() > row["best"].get<double>())) row["best"] = best;
        }
      }
    } catch (const std::exception&) {
      // Unreadable: listed without rows.
    }
    runs.push_back(std::move(row));
  }
  return runs;
}

nlohmann::json run_view(const fs::path& root, const fs::path& run) {
  const std::string kind = kind_of(run);
  std::error_code error;
  const fs::path real_root = fs::canonical(root, error);
  nlohmann::json view = {{"path", run == real_root ? "." : fs::relative(run, real_root).generic_string()},
                         {"kind", kind},
                         {"finished", is_plain_file(run / "best.json")},
                         {"columns", csv_columns(run_file(run, kind == "map-elites" ? "qd.csv" : "stats.csv"))},
                         {"generations", nlohmann::json::array()},
                         {"archive", nullptr}};
  if (fs::symlink_status(run / "generations", error).type() == fs::file_type::directory) {
    std::vector<int> kept;
    for (const fs::directory_entry& entry : fs::directory_iterator(run / "generations", error)) {
      const std::string name = entry.path().filename().string();
      int number = 0;
      const auto [end, bad] = std::from_chars(name.data(), name.data() + name.size(), number);
      if (bad == std::errc() && std::string_view(end) == ".json" && entry.is_regular_file()) kept.push_back(number);
    }
    std::sort(kept.begin(), kept.end());
    view["generations"] = kept;
  }
  if (kind == "map-elites" && is_plain_file(run / "archive.json")) {
    nlohmann::json archive = read_json_file(run / "archive.json");
    for (nlohmann::json& elite : archive.at("elites")) elite.erase("genes");
    view["archive"] = std::move(archive);
  }
  return view;
}

}  // namespace bipedevo
