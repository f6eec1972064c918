// A controller that records its lifecycle calls into a file named by its parameters,
// so tests can check order and unwinding.
#include <fstream>

#include "ggtwin/controller.h"

namespace {
class LifecycleProbe final : public ggtwin::Controller {
 public:
  void configure(const ggtwin::PluginContext& ctx) override {
    log_ = ctx.params.get_string("log_file");
    write("configure");
  }
  void activate() override { write("activate"); }
  void deactivate() override { write("deactivate"); }
  void cleanup() override { write("cleanup"); }
  ggtwin::ControlCommand update(const ggtwin::Observation&) override { return {}; }

 private:
  void write(const char* what) const { std::ofstream(log_, std::ios::app) << what << "\n"; }
  std::string log_;
};
}  // namespace

GGTWIN_REGISTER_PLUGIN(LifecycleProbe, "test_lifecycle_probe", "controller",
                       "test: records lifecycle")
