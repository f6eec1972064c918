#include "ggtwin/plugin_registry.h"

#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <set>

#include "ggtwin/error.h"

namespace ggtwin {
namespace {

std::filesystem::path executable_dir() {
  std::error_code ec;
  auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::filesystem::path{} : exe.parent_path();
}

void add_unique(std::vector<std::filesystem::path>& out, const std::filesystem::path& p) {
  if (p.empty()) return;
  std::error_code ec;
  auto canonical = std::filesystem::weakly_canonical(p, ec);
  const auto& key = ec ? p : canonical;
  if (std::find(out.begin(), out.end(), key) == out.end()) out.push_back(key);
}

bool looks_like_plugin(const std::filesystem::path& p) {
  const std::string f = p.filename().string();
  return f.find("ggtwin_plugin_") != std::string::npos && p.extension() == ".so";
}

}  // namespace

std::vector<std::filesystem::path> plugin_search_path() {
  std::vector<std::filesystem::path> dirs;
  if (const char* env = std::getenv("GGTWIN_PLUGIN_PATH"); env != nullptr) {
    std::string s = env;
    std::size_t start = 0;
    while (start <= s.size()) {
      const std::size_t colon = s.find(':', start);
      const std::string part =
          s.substr(start, colon == std::string::npos ? std::string::npos : colon - start);
      if (!part.empty()) add_unique(dirs, part);
      if (colon == std::string::npos) break;
      start = colon + 1;
    }
  }
  const auto exe = executable_dir();
  if (!exe.empty()) add_unique(dirs, exe.parent_path() / GGTWIN_PLUGIN_SUBDIR);
  add_unique(dirs, GGTWIN_BUILD_PLUGIN_DIR);
  add_unique(dirs, GGTWIN_INSTALL_PLUGIN_DIR);
  return dirs;
}

PluginRegistry PluginRegistry::discover() { return discover(plugin_search_path()); }

PluginRegistry PluginRegistry::discover(const std::vector<std::filesystem::path>& folders) {
  PluginRegistry r;
  std::set<std::string> seen;
  for (const auto& dir : folders) {
    std::error_code ec;
    if (!std::filesystem::is_directory(dir, ec)) continue;
    std::vector<std::filesystem::path> files;
    for (const auto& e : std::filesystem::directory_iterator(dir, ec)) {
      if (looks_like_plugin(e.path())) files.push_back(e.path());
    }
    std::sort(files.begin(), files.end());  // stable order, whatever the file system's
    for (const auto& f : files) {
      try {
        LoadedPlugin p = load_plugin_library(f);
        if (seen.insert(p.descriptor().name).second) r.plugins_.push_back(std::move(p));
      } catch (const PluginError& e) {
        r.problems_.emplace_back(e.what());
      }
    }
  }
  return r;
}

const LoadedPlugin* PluginRegistry::find(const std::string& name) const {
  for (const auto& p : plugins_) {
    if (p.descriptor().name == name) return &p;
  }
  return nullptr;
}

std::vector<std::string> PluginRegistry::names_of_kind(PluginKind kind) const {
  std::vector<std::string> names;
  for (const auto& p : plugins_) {
    if (p.descriptor().kind == kind) names.push_back(p.descriptor().name);
  }
  return names;
}

}  // namespace ggtwin
