#include "ggtwin/managed_plugin.h"

#include "ggtwin/error.h"

namespace ggtwin {
namespace {
const char* state_name(LifecycleState s) {
  switch (s) {
    case LifecycleState::unconfigured:
      return "unconfigured";
    case LifecycleState::inactive:
      return "inactive";
    case LifecycleState::active:
      return "active";
  }
  return "?";
}
}  // namespace

ManagedPlugin::ManagedPlugin(std::shared_ptr<Plugin> instance, PluginKind kind, std::string name)
    : instance_(std::move(instance)), kind_(kind), name_(std::move(name)) {}

ManagedPlugin::~ManagedPlugin() {
  if (!instance_) return;  // moved from
  // Unwind so hardware is left stopped even when a run is aborted by an exception.
  try {
    if (state_ == LifecycleState::active) deactivate();
    if (state_ == LifecycleState::inactive) cleanup();
  } catch (...) {  // a destructor must not throw; the instance is released regardless
  }
}

void ManagedPlugin::expect(LifecycleState required, const char* transition) const {
  if (state_ != required) {
    throw std::logic_error("plugin '" + name_ + "': " + transition + " needs state " +
                           state_name(required) + ", it is " + state_name(state_));
  }
}

void ManagedPlugin::configure(const PluginContext& context) {
  expect(LifecycleState::unconfigured, "configure");
  instance_->configure(context);
  state_ = LifecycleState::inactive;
  context.params.require_all_used();
}

void ManagedPlugin::activate() {
  expect(LifecycleState::inactive, "activate");
  instance_->activate();
  state_ = LifecycleState::active;
}

void ManagedPlugin::deactivate() {
  expect(LifecycleState::active, "deactivate");
  state_ = LifecycleState::inactive;
  instance_->deactivate();
}

void ManagedPlugin::cleanup() {
  expect(LifecycleState::inactive, "cleanup");
  state_ = LifecycleState::unconfigured;
  instance_->cleanup();
}

}  // namespace ggtwin
