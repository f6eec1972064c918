// The roles a plugin can play.
#pragma once

#include <array>
#include <optional>
#include <string_view>

namespace ggtwin {

enum class PluginKind { camera, arm, gripper, detector, controller, world };

inline constexpr std::array<PluginKind, 6> kAllPluginKinds = {
    PluginKind::camera,   PluginKind::arm,        PluginKind::gripper,
    PluginKind::detector, PluginKind::controller, PluginKind::world};

const char* to_string(PluginKind kind);
std::optional<PluginKind> parse_plugin_kind(std::string_view text);

}  // namespace ggtwin
