// spdlog set-up: one stderr sink, levels by name (trace, debug, info, warn, error, off).
#pragma once

#include <spdlog/logger.h>

#include <memory>
#include <string>

namespace ggtwin {

// Throws InputError for an unknown level name.
void set_log_level(const std::string& level);
// A logger writing to stderr, tagged with `name`; shared by name.
std::shared_ptr<spdlog::logger> get_logger(const std::string& name);

}  // namespace ggtwin
