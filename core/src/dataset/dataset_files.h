// Helpers shared by the dataset readers (private to core).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace ggtwin::dataset {

// Regular files under `dir` (recursively) whose name ends with `suffix`, sorted by path.
// Throws InputError when `dir` is not a folder.
std::vector<std::filesystem::path> find_files_with_suffix(const std::filesystem::path& dir,
                                                          const std::string& suffix,
                                                          const std::string& kind);

// `path` with the trailing `from` of its file name replaced by `to`.
std::filesystem::path replace_suffix(const std::filesystem::path& path, const std::string& from,
                                     const std::string& to);

}  // namespace ggtwin::dataset
