#include "dataset_files.h"

#include <algorithm>

#include "ggtwin/error.h"

namespace ggtwin::dataset {

std::vector<std::filesystem::path> find_files_with_suffix(const std::filesystem::path& dir,
                                                          const std::string& suffix,
                                                          const std::string& kind) {
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) {
    throw InputError(kind + " dataset '" + dir.string() + "': not a folder");
  }
  std::vector<std::filesystem::path> files;
  for (auto it = std::filesystem::recursive_directory_iterator(dir, ec);
       !ec && it != std::filesystem::recursive_directory_iterator(); it.increment(ec)) {
    if (!it->is_regular_file(ec)) continue;
    const std::string name = it->path().filename().string();
    if (name.size() >= suffix.size() &&
        name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0) {
      files.push_back(it->path());
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::filesystem::path replace_suffix(const std::filesystem::path& path, const std::string& from,
                                     const std::string& to) {
  std::string name = path.filename().string();
  name.replace(name.size() - from.size(), from.size(), to);
  return path.parent_path() / name;
}

}  // namespace ggtwin::dataset
