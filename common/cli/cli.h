// Pieces both programs' command lines share: options parsed by a from_string function, and the
// signals that ask a program to stop.
#pragma once

#include <atomic>
#include <initializer_list>
#include <stdexcept>
#include <string>

#include <CLI/CLI.hpp>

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

// Installs handlers that set the returned flag when one of `signals` arrives (once per process).
const std::atomic<bool>& stop_on_signals(std::initializer_list<int> signals);

}  // namespace bipedevo
