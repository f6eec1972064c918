// librealsense2 opened at run time: the function table and error checking (every rs2
// call reports through an rs2_error** out-parameter, turned here into an exception).
#pragma once

#include <string>

#include "ggtwin/hw/dynamic_library.h"
#include "rs2_api.h"

namespace ggtwin::realsense {

struct Rs2Library {
  explicit Rs2Library(const std::string& path);
  // Throws InputError "librealsense2: <function>: <message>" when *error is set.
  void check(rs2_error* error, const char* call) const;

  hw::DynamicLibrary lib;
#define GGTWIN_RS2_FN(name) decltype(&::name) name = nullptr;
#include "rs2_functions.inc"
#undef GGTWIN_RS2_FN
};

}  // namespace ggtwin::realsense
