// Declares a future ABI version; the loader must refuse it before reading further.
#include "ggtwin/plugin_abi.h"

namespace {
const ggtwin_plugin_info info = {GGTWIN_PLUGIN_ABI_VERSION + 998u,
                                 sizeof(ggtwin_plugin_info),
                                 alignof(ggtwin_plugin_info),
                                 0u,
                                 "test_future_abi",
                                 "camera",
                                 "test: wrong ABI",
                                 "gcc-cxx11abi",
                                 nullptr,
                                 nullptr};
}
extern "C" __attribute__((visibility("default"))) const ggtwin_plugin_info* ggtwin_plugin_entry() {
  return &info;
}
