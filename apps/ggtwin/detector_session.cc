#include "detector_session.h"

#include "ggtwin/error.h"
#include "ggtwin/logging.h"

namespace ggtwin::cli {

DetectorSession::DetectorSession(const std::string& plugin_name, const std::string& yaml_params)
    : registry_(PluginRegistry::discover()) {
  const LoadedPlugin* p = registry_.find(plugin_name);
  if (p == nullptr)
    throw PluginError("detector plugin '" + plugin_name + "' not found (see ggtwin plugins)");
  if (p->descriptor().kind != PluginKind::detector)
    throw PluginError("plugin '" + plugin_name + "' is not a detector");
  managed_ = std::make_unique<ManagedPlugin>(p->create(), PluginKind::detector, plugin_name);
  PluginContext ctx;
  ctx.role = "detector";
  ctx.params = Params::from_yaml(yaml_params.empty() ? "{}" : yaml_params, "<command line>");
  ctx.clock = &clock_;
  ctx.logger = get_logger(plugin_name);
  managed_->configure(ctx);
  managed_->activate();
}

}  // namespace ggtwin::cli
