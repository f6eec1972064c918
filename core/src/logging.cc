#include "ggtwin/logging.h"

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include "ggtwin/error.h"

namespace ggtwin {

void set_log_level(const std::string& level) {
  const auto l = spdlog::level::from_str(level);
  // from_str answers "off" for names it does not know; only accept "off" when asked.
  if (l == spdlog::level::off && level != "off") {
    throw InputError("unknown log level '" + level +
                     "' (expected trace, debug, info, warn, error, critical or off)");
  }
  spdlog::set_level(l);
}

std::shared_ptr<spdlog::logger> get_logger(const std::string& name) {
  if (auto existing = spdlog::get(name)) return existing;
  try {
    auto logger = spdlog::stderr_color_mt(name);
    logger->set_pattern("[%H:%M:%S.%e] [%n] [%^%l%$] %v");
    return logger;
  } catch (const spdlog::spdlog_ex&) {
    return spdlog::get(name);  // created concurrently by another thread
  }
}

}  // namespace ggtwin
