// A search's own settings, declared in the search's own file: its flags, its section of
// config.json and its range checks all come from one field list there (SettingsOf), so adding a
// search adds no field to MasterConfig. MasterConfig holds every registered search's settings
// (SearchSettingsSet), since the flags of all of them are parsed before one is chosen.
#pragma once

#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "common/cli/cli.h"
#include "common/util/fields.h"

namespace bipedevo {

class SearchSettings {
 public:
  virtual ~SearchSettings() = default;
  [[nodiscard]] virtual std::unique_ptr<SearchSettings> clone() const = 0;
  // Adds a flag per field to `group`, each recorded under its field name in `by_field`.
  virtual void add_options(CLI::App& app, const std::string& group, std::map<std::string, CLI::Option*>& by_field) = 0;
  // The fields as config.json's section records them, and back (a missing field keeps its
  // default; a mistyped one is refused naming it).
  [[nodiscard]] virtual nlohmann::json to_json() const = 0;
  virtual void from_json(const nlohmann::json& section) = 0;
  // Throws std::invalid_argument naming a field outside its range.
  virtual void check_ranges() const = 0;
};

// The settings of type Config, whichever field list declares them.
template <typename Config>
class TypedSettings : public SearchSettings {
 public:
  Config value;
};

// Settings whose fields `Fields::visit(config, visit)` lists, calling
// visit(name, field, help, range) for each field of `config` (const or not).
template <typename Config, typename Fields>
class SettingsOf final : public TypedSettings<Config> {
 public:
  [[nodiscard]] std::unique_ptr<SearchSettings> clone() const override { return std::make_unique<SettingsOf>(*this); }
  void add_options(CLI::App& app, const std::string& group, std::map<std::string, CLI::Option*>& by_field) override {
    Fields::visit(this->value, [&](const char* name, auto& field, const char* help, const auto& range) {
      by_field[name] = add_field_option(app, name, field, help, range)->group(group);
    });
  }
  [[nodiscard]] nlohmann::json to_json() const override {
    nlohmann::json j = nlohmann::json::object();
    Fields::visit(this->value,
                  [&](const char* name, const auto& field, const char*, const auto&) { j[name] = field_to_json(field); });
    return j;
  }
  void from_json(const nlohmann::json& section) override {
    Fields::visit(this->value, [&](const char* name, auto& field, const char*, const auto&) {
      if (const auto it = section.find(name); it != section.end()) field_from_json(*it, "", name, field);
    });
  }
  void check_ranges() const override {
    Fields::visit(this->value, [](const char* name, const auto& field, const char*, const auto& range) {
      require_in("", flag_name(name).c_str(), field, range);
    });
  }
};

// Every registered search's settings, by the search's name; copied by value.
class SearchSettingsSet {
 public:
  SearchSettingsSet();  // each registered kind's defaults (master/algorithms.cpp)
  SearchSettingsSet(const SearchSettingsSet& other);
  SearchSettingsSet& operator=(const SearchSettingsSet& other);
  SearchSettingsSet(SearchSettingsSet&&) noexcept = default;
  SearchSettingsSet& operator=(SearchSettingsSet&&) noexcept = default;
  ~SearchSettingsSet() = default;

  // The settings of `search`, or nullptr when it declares none.
  [[nodiscard]] SearchSettings* find(const std::string& search);
  [[nodiscard]] const SearchSettings* find(const std::string& search) const;
  // The settings of `search` as its Config (std::logic_error if it declared no such type).
  template <typename Config>
  [[nodiscard]] Config& of(const std::string& search) {
    return const_cast<Config&>(std::as_const(*this).of<Config>(search));
  }
  template <typename Config>
  [[nodiscard]] const Config& of(const std::string& search) const {
    const auto* typed = dynamic_cast<const TypedSettings<Config>*>(find(search));
    if (typed == nullptr) throw std::logic_error("search " + search + " declares no such settings");
    return typed->value;
  }

 private:
  std::map<std::string, std::unique_ptr<SearchSettings>> by_search_;
};

}  // namespace bipedevo
