// Where the read-only shared data (official weights, samples, meshes) lives.
// One setting: $GGTWIN_SHARED_DATA, default <source>/../shared/data.
#pragma once

#include <filesystem>
#include <optional>

namespace ggtwin {

std::filesystem::path shared_data_dir();
// The path of `relative` under shared_data_dir(), or nullopt when it does not exist;
// tests skip with a message naming the missing path.
std::optional<std::filesystem::path> find_shared_data(const std::filesystem::path& relative);

}  // namespace ggtwin
