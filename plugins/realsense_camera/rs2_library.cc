#include "rs2_library.h"

#include "ggtwin/error.h"

namespace ggtwin::realsense {

Rs2Library::Rs2Library(const std::string& path) : lib(path, "librealsense2") {
#define GGTWIN_RS2_FN(name) lib.resolve(name, #name);
#include "rs2_functions.inc"
#undef GGTWIN_RS2_FN
}

void Rs2Library::check(rs2_error* error, const char* call) const {
  if (error == nullptr) return;
  const char* msg = rs2_get_error_message(error);
  const char* fn = rs2_get_failed_function(error);
  std::string text = std::string("librealsense2: ") + (fn != nullptr && *fn ? fn : call) + ": " +
                     (msg != nullptr ? msg : "unknown error");
  rs2_free_error(error);
  throw InputError(text);
}

}  // namespace ggtwin::realsense
