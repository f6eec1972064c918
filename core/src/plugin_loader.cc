#include "ggtwin/plugin_loader.h"

#include <dlfcn.h>

#include <array>
#include <cstring>

#include "ggtwin/arm.h"
#include "ggtwin/controller.h"
#include "ggtwin/depth_camera.h"
#include "ggtwin/error.h"
#include "ggtwin/grasp_detector.h"
#include "ggtwin/gripper.h"
#include "ggtwin/world.h"

namespace ggtwin {

// Owns one dlopen handle; closed when the last LoadedPlugin and instance are gone.
class PluginLibrary {
 public:
  PluginLibrary(void* handle, std::filesystem::path path)
      : handle_(handle), path_(std::move(path)) {}
  PluginLibrary(const PluginLibrary&) = delete;
  PluginLibrary& operator=(const PluginLibrary&) = delete;
  ~PluginLibrary() {
    if (handle_ != nullptr) dlclose(handle_);
  }
  [[nodiscard]] void* symbol(const char* name) const { return dlsym(handle_, name); }

 private:
  void* handle_;
  std::filesystem::path path_;
};

namespace {

std::string dl_error() {
  const char* e = dlerror();
  return e != nullptr ? e : "unknown dlopen error";
}

void check_handshake(const ggtwin_plugin_info* info, const std::string& where) {
  if (info == nullptr) throw PluginError(where + ": entry point returned no plugin info");
  if (info->abi_version != GGTWIN_PLUGIN_ABI_VERSION) {
    throw PluginError(where + ": plugin ABI version " + std::to_string(info->abi_version) +
                      ", this ggtwin speaks " + std::to_string(GGTWIN_PLUGIN_ABI_VERSION) +
                      " (rebuild the plugin against this ggtwin)");
  }
  if (info->info_size != sizeof(ggtwin_plugin_info) ||
      info->info_align != alignof(ggtwin_plugin_info)) {
    throw PluginError(where + ": plugin info struct is " + std::to_string(info->info_size) +
                      " bytes aligned to " + std::to_string(info->info_align) + ", expected " +
                      std::to_string(sizeof(ggtwin_plugin_info)) + " aligned to " +
                      std::to_string(alignof(ggtwin_plugin_info)));
  }
  if (info->cxx_abi == nullptr || std::strcmp(info->cxx_abi, kCxxAbiTag) != 0) {
    throw PluginError(where + ": plugin built with C++ ABI '" +
                      std::string(info->cxx_abi != nullptr ? info->cxx_abi : "?") +
                      "', this ggtwin uses '" + kCxxAbiTag + "'");
  }
  if (info->name == nullptr || *info->name == '\0')
    throw PluginError(where + ": plugin has no name");
  if (info->create == nullptr || info->destroy == nullptr) {
    throw PluginError(where + ": plugin info lacks create/destroy functions");
  }
}

}  // namespace

bool implements_kind(const Plugin& instance, PluginKind kind) {
  switch (kind) {
    case PluginKind::camera:
      return dynamic_cast<const DepthCamera*>(&instance) != nullptr;
    case PluginKind::arm:
      return dynamic_cast<const Arm*>(&instance) != nullptr;
    case PluginKind::gripper:
      return dynamic_cast<const Gripper*>(&instance) != nullptr;
    case PluginKind::detector:
      return dynamic_cast<const GraspDetector*>(&instance) != nullptr;
    case PluginKind::controller:
      return dynamic_cast<const Controller*>(&instance) != nullptr;
    case PluginKind::world:
      return dynamic_cast<const World*>(&instance) != nullptr;
  }
  return false;
}

LoadedPlugin::LoadedPlugin(std::shared_ptr<PluginLibrary> library, const ggtwin_plugin_info* info,
                           PluginDescriptor descriptor)
    : library_(std::move(library)), info_(info), descriptor_(std::move(descriptor)) {}

std::shared_ptr<Plugin> LoadedPlugin::create() const {
  std::array<char, 512> error{};
  void* raw = info_->create(error.data(), error.size());
  const std::string where = "plugin '" + descriptor_.name + "' (" + descriptor_.path.string() + ")";
  if (raw == nullptr) {
    throw PluginError(where +
                      ": factory failed: " + (error[0] != '\0' ? error.data() : "no reason given"));
  }
  // The deleter holds the library, so it is never unloaded while this object lives.
  std::shared_ptr<PluginLibrary> keep = library_;
  auto destroy = info_->destroy;
  std::shared_ptr<Plugin> instance(static_cast<Plugin*>(raw),
                                   [keep, destroy](Plugin* p) { destroy(p); });
  if (!implements_kind(*instance, descriptor_.kind)) {
    throw PluginError(where + ": declares kind '" + to_string(descriptor_.kind) +
                      "' but does not implement that interface");
  }
  return instance;
}

LoadedPlugin load_plugin_library(const std::filesystem::path& path) {
  const std::string where = path.string();
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw PluginError(where + ": plugin library not found");
  dlerror();
  void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) throw PluginError(where + ": cannot load plugin library: " + dl_error());
  auto library = std::make_shared<PluginLibrary>(handle, path);
  void* sym = library->symbol(GGTWIN_PLUGIN_ENTRY_SYMBOL);
  if (sym == nullptr) {
    throw PluginError(where + ": not a ggtwin plugin (no '" GGTWIN_PLUGIN_ENTRY_SYMBOL "' symbol)");
  }
  ggtwin_plugin_entry_fn entry = nullptr;
  static_assert(sizeof(entry) == sizeof(sym));
  std::memcpy(&entry, &sym, sizeof(entry));  // object-to-function pointer, POSIX-sanctioned
  const ggtwin_plugin_info* info = entry();
  check_handshake(info, where);
  const auto kind = parse_plugin_kind(info->kind != nullptr ? info->kind : "");
  if (!kind) {
    throw PluginError(where + ": plugin '" + info->name + "' has unknown kind '" +
                      (info->kind != nullptr ? info->kind : "") +
                      "' (expected camera, arm, gripper, detector, controller or world)");
  }
  PluginDescriptor d;
  d.name = info->name;
  d.kind = *kind;
  d.description = info->description != nullptr ? info->description : "";
  d.abi_version = info->abi_version;
  d.path = std::filesystem::absolute(path);
  return LoadedPlugin(std::move(library), info, std::move(d));
}

}  // namespace ggtwin
