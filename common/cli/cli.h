// Pieces both programs' command lines share: options parsed by a from_string function, and the
// signals that ask a program to stop.
#pragma once

#include <algorithm>
#include <atomic>
#include <initializer_list>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>

#include <CLI/CLI.hpp>

#include "common/util/fields.h"

namespace bipedevo {

// An option whose text goes through `parse` (e.g. controller_from_string) into `field`; a parse
// error becomes CLI11's validation error, quoting parse's message.
template <typename T, typename Parse>
CLI::Option* add_parsed_option(CLI::App& app, const std::string& flag, T& field, Parse parse,
                               const std::string& help) {
  return app.add_option_function<std::string>(
      flag,
      [&field, parse, flag](const std::string& text) {
        try {
          field = parse(text);
        } catch (const std::invalid_argument& error) {
          throw CLI::ValidationError(flag, error.what());
        }
      },
      help);
}

// "--time-step-s" for the field time_step_s.
[[nodiscard]] inline std::string flag_name(const char* field) {
  std::string name = field;
  std::replace(name.begin(), name.end(), '_', '-');
  return "--" + name;
}

// A field's value as its help text shows it ("(default 200)").
template <typename T>
std::string default_text(const T& value) {
  if constexpr (NamedChoice<T>) {
    return to_string(value);
  } else if constexpr (std::is_same_v<T, bool>) {
    return value ? "true" : "false";
  } else {
    std::ostringstream out;
    out << value;
    return out.str();
  }
}

// The flag of one field of a field list: an enum parsed by its from_string, a Switch as a flag
// without a value, anything else as CLI11 parses it. The help ends with the field's default.
template <typename T, typename Limits>
CLI::Option* add_field_option(CLI::App& app, const char* name, T& field, const std::string& help, const Limits&) {
  const std::string flag = flag_name(name);
  if constexpr (std::is_same_v<Limits, Switch>) {
    return app.add_flag(flag, field, help);
  } else {
    const std::string description = help + " (default " + default_text(field) + ")";
    if constexpr (NamedChoice<T>) {
      const auto parse = [](const std::string& text) {
        T value{};
        from_string(text, value);
        return value;
      };
      return add_parsed_option(app, flag, field, parse, description);
    } else {
      return app.add_option(flag, field, description);
    }
  }
}

// Installs handlers that set the returned flag when one of `signals` arrives (once per process).
const std::atomic<bool>& stop_on_signals(std::initializer_list<int> signals);

}  // namespace bipedevo
