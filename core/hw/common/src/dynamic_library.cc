#include "ggtwin/hw/dynamic_library.h"

#include <dlfcn.h>

#include "ggtwin/error.h"

namespace ggtwin::hw {

DynamicLibrary::DynamicLibrary(const std::string& path_or_name, std::string what)
    : path_(path_or_name), what_(std::move(what)) {
  dlerror();
  handle_ = dlopen(path_or_name.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle_ == nullptr) {
    const char* why = dlerror();
    throw InputError(what_ + " not found: cannot load '" + path_or_name + "' (" +
                     (why != nullptr ? why : "unknown reason") +
                     "); install it or set the plugin's 'library' parameter");
  }
}

DynamicLibrary::~DynamicLibrary() {
  if (handle_ != nullptr) dlclose(handle_);
}

void* DynamicLibrary::address(const char* symbol) const {
  dlerror();
  void* p = dlsym(handle_, symbol);
  if (p == nullptr) {
    throw InputError(what_ + " at '" + path_ + "' lacks the function '" + symbol +
                     "' (wrong or too old a version?)");
  }
  return p;
}

}  // namespace ggtwin::hw
