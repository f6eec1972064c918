#include "ggtwin/shared_data.h"

#include <cstdlib>

namespace ggtwin {

std::filesystem::path shared_data_dir() {
  if (const char* env = std::getenv("GGTWIN_SHARED_DATA"); env != nullptr && *env != '\0') {
    return env;
  }
  return GGTWIN_DEFAULT_SHARED_DATA;
}

std::optional<std::filesystem::path> find_shared_data(const std::filesystem::path& relative) {
  std::filesystem::path p = shared_data_dir() / relative;
  std::error_code ec;
  if (std::filesystem::exists(p, ec)) return p;
  return std::nullopt;
}

}  // namespace ggtwin
