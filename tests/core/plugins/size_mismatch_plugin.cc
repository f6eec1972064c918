// Right ABI number, but an info struct of another size (a stale header).
#include "ggtwin/plugin_abi.h"

namespace {
const ggtwin_plugin_info info = {GGTWIN_PLUGIN_ABI_VERSION,
                                 sizeof(ggtwin_plugin_info) - 8u,
                                 alignof(ggtwin_plugin_info),
                                 0u,
                                 "test_size_mismatch",
                                 "camera",
                                 "test: wrong info size",
                                 "gcc-cxx11abi",
                                 nullptr,
                                 nullptr};
}
extern "C" __attribute__((visibility("default"))) const ggtwin_plugin_info* ggtwin_plugin_entry() {
  return &info;
}
