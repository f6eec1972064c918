// Writes a file so that readers never see it half-written: temp file + rename.
#pragma once

#include <filesystem>
#include <functional>
#include <ostream>
#include <string>

namespace ggtwin {

// Calls write(stream) on a temporary file beside `path`, then renames it over `path`.
// On any failure the temporary is removed and an exception propagates.
void write_file_atomically(const std::filesystem::path& path,
                           const std::function<void(std::ostream&)>& write);
void write_text_atomically(const std::filesystem::path& path, const std::string& text);
// Copies `from` to `to` the same way, creating `to`'s folder.
void copy_file_atomically(const std::filesystem::path& from, const std::filesystem::path& to);

}  // namespace ggtwin
