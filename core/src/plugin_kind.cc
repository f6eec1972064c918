#include "ggtwin/plugin_kind.h"

namespace ggtwin {

const char* to_string(PluginKind kind) {
  switch (kind) {
    case PluginKind::camera:
      return "camera";
    case PluginKind::arm:
      return "arm";
    case PluginKind::gripper:
      return "gripper";
    case PluginKind::detector:
      return "detector";
    case PluginKind::controller:
      return "controller";
    case PluginKind::world:
      return "world";
  }
  return "unknown";
}

std::optional<PluginKind> parse_plugin_kind(std::string_view text) {
  for (PluginKind k : kAllPluginKinds) {
    if (text == to_string(k)) return k;
  }
  return std::nullopt;
}

}  // namespace ggtwin
