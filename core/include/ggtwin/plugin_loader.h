// Opens plugin libraries, checks the ABI handshake and creates instances. A library
// stays loaded while any of its instances lives (each instance holds the library).
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>

#include "ggtwin/plugin.h"
#include "ggtwin/plugin_kind.h"

namespace ggtwin {

struct PluginDescriptor {
  std::string name;
  PluginKind kind = PluginKind::camera;
  std::string description;
  std::uint32_t abi_version = 0;
  std::filesystem::path path;
};

class PluginLibrary;

class LoadedPlugin {
 public:
  LoadedPlugin(std::shared_ptr<PluginLibrary> library, const ggtwin_plugin_info* info,
               PluginDescriptor descriptor);
  [[nodiscard]] const PluginDescriptor& descriptor() const { return descriptor_; }
  // A new instance, checked to implement its kind's interface. Throws PluginError when
  // the factory fails. The instance keeps the library loaded.
  [[nodiscard]] std::shared_ptr<Plugin> create() const;

 private:
  std::shared_ptr<PluginLibrary> library_;
  const ggtwin_plugin_info* info_;
  PluginDescriptor descriptor_;
};

// dlopen + handshake. Throws PluginError: library not found or not loadable, entry symbol
// missing, ABI version / info size / alignment / C++ ABI mismatch, unknown kind.
LoadedPlugin load_plugin_library(const std::filesystem::path& path);

// True when `instance` implements the interface of `kind`.
bool implements_kind(const Plugin& instance, PluginKind kind);

}  // namespace ggtwin
