#include "common/util/logging.h"

#include <stdexcept>

#include <spdlog/sinks/stdout_color_sinks.h>

namespace bipedevo::log {

void init(const std::string& program, spdlog::level::level_enum level) {
  auto logger = spdlog::get(program);
  if (!logger) logger = spdlog::stderr_color_mt(program);
  logger->set_pattern("[%Y-%m-%d %H:%M:%S.%e] [%n] [%l] %v");
  logger->set_level(level);
  spdlog::set_default_logger(logger);
}

std::shared_ptr<spdlog::logger> get() { return spdlog::default_logger(); }

spdlog::level::level_enum level_from_string(const std::string& text) {
  const auto level = spdlog::level::from_str(text);
  if (level == spdlog::level::off && text != "off") {
    throw std::invalid_argument("log level must be trace, debug, info, warn, error or off, got \"" + text + "\"");
  }
  return level;
}

}  // namespace bipedevo::log
