#include "ggtwin/plugin_params.h"

#include <memory>

#include "ggtwin/clock.h"
#include "ggtwin/error.h"
#include "ggtwin/logging.h"
#include "ggtwin/managed_plugin.h"
#include "ggtwin/world.h"

namespace ggtwin {
namespace {

// The plugins a described plugin is configured after, released in reverse order.
class SupportRig {
 public:
  SupportRig(const PluginRegistry& registry, PluginKind described) : registry_(registry) {
    if (described != PluginKind::world) add("sim_world", PluginKind::world);
    if (described == PluginKind::gripper) add("sim_arm", PluginKind::arm);
  }
  SupportRig(const SupportRig&) = delete;
  SupportRig& operator=(const SupportRig&) = delete;
  ~SupportRig() {
    while (!plugins_.empty()) plugins_.pop_back();
  }

  [[nodiscard]] PluginContext context(PluginKind kind, Params params) const {
    PluginContext ctx;
    ctx.role = to_string(kind);
    ctx.params = std::move(params);
    ctx.clock = world_ != nullptr ? &world_->clock() : static_cast<const Clock*>(&wall_clock_);
    ctx.world = world_;
    return ctx;
  }

 private:
  // A support plugin that is missing or fails to configure is left out: the described
  // plugin then says what it lacks, and describe reports that as where it stopped.
  void add(const std::string& name, PluginKind kind) {
    const LoadedPlugin* loaded = registry_.find(name);
    if (loaded == nullptr || loaded->descriptor().kind != kind) return;
    try {
      auto managed = std::make_unique<ManagedPlugin>(loaded->create(), kind, name);
      PluginContext ctx = context(kind, Params::empty("<describe support " + name + ">"));
      ctx.logger = get_logger(name);
      managed->configure(ctx);
      if (kind == PluginKind::world) world_ = &managed->as<World>();
      plugins_.push_back(std::move(managed));
    } catch (const std::exception&) {
    }
  }

  const PluginRegistry& registry_;
  SteadyClock wall_clock_;
  World* world_ = nullptr;
  std::vector<std::unique_ptr<ManagedPlugin>> plugins_;
};

}  // namespace

PluginParams describe_plugin_params(const PluginRegistry& registry, const std::string& name) {
  const LoadedPlugin* loaded = registry.find(name);
  if (loaded == nullptr) {
    throw InputError("no plugin named '" + name + "' (`ggtwin plugins` lists those found)");
  }
  PluginParams out;
  out.name = name;
  out.kind = loaded->descriptor().kind;
  out.description = loaded->descriptor().description;
  const SupportRig support(registry, out.kind);
  auto recorder = std::make_shared<ParamRecorder>();
  {
    ManagedPlugin plugin(loaded->create(), out.kind, name);
    PluginContext ctx = support.context(out.kind, Params::describe_into(recorder, "<describe>"));
    ctx.logger = get_logger(name);
    try {
      plugin.configure(ctx);
    } catch (const std::exception& e) {
      out.stopped = e.what();
    }
  }  // the plugin goes before the world and arm it was configured against
  out.params = recorder->records();
  return out;
}

}  // namespace ggtwin
