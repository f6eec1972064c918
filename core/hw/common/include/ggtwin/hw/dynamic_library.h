// A vendor C library opened at run time (dlopen), so plugins build where the SDK is not
// installed and say clearly, when run, which library or symbol is missing.
#pragma once

#include <string>

namespace ggtwin::hw {

class DynamicLibrary {
 public:
  // `what` names the library in messages (e.g. "librealsense2"). A bare file name is
  // searched the dlopen way (LD_LIBRARY_PATH, ld.so.cache). Throws InputError.
  DynamicLibrary(const std::string& path_or_name, std::string what);
  DynamicLibrary(const DynamicLibrary&) = delete;
  DynamicLibrary& operator=(const DynamicLibrary&) = delete;
  ~DynamicLibrary();

  // The address of a C function; throws InputError naming the missing symbol.
  template <class Fn>
  void resolve(Fn*& fn, const char* symbol) const {
    fn = reinterpret_cast<Fn*>(address(symbol));
  }
  [[nodiscard]] const std::string& path() const { return path_; }

 private:
  [[nodiscard]] void* address(const char* symbol) const;
  void* handle_ = nullptr;
  std::string path_;
  std::string what_;
};

}  // namespace ggtwin::hw
