// One plugin instance with its lifecycle enforced: configure -> activate -> deactivate
// -> cleanup, in that order only; the destructor unwinds whatever state it is in.
#pragma once

#include <memory>
#include <string>

#include "ggtwin/plugin.h"
#include "ggtwin/plugin_kind.h"

namespace ggtwin {

enum class LifecycleState { unconfigured, inactive, active };

class ManagedPlugin {
 public:
  ManagedPlugin(std::shared_ptr<Plugin> instance, PluginKind kind, std::string name);
  ManagedPlugin(ManagedPlugin&&) noexcept = default;
  ManagedPlugin& operator=(ManagedPlugin&&) noexcept = default;
  ManagedPlugin(const ManagedPlugin&) = delete;
  ManagedPlugin& operator=(const ManagedPlugin&) = delete;
  ~ManagedPlugin();

  // configure() also refuses parameters the plugin did not read (unknown keys).
  void configure(const PluginContext& context);
  void activate();
  void deactivate();
  void cleanup();

  [[nodiscard]] LifecycleState state() const { return state_; }
  [[nodiscard]] PluginKind kind() const { return kind_; }
  [[nodiscard]] const std::string& name() const { return name_; }
  template <class Interface>
  [[nodiscard]] Interface& as() const {
    return dynamic_cast<Interface&>(*instance_);
  }

 private:
  void expect(LifecycleState required, const char* transition) const;
  std::shared_ptr<Plugin> instance_;
  PluginKind kind_;
  std::string name_;
  LifecycleState state_ = LifecycleState::unconfigured;
};

}  // namespace ggtwin
