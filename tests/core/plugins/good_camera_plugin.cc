// A well-formed camera plugin: serves a constant depth plane, for loader tests.
#include "ggtwin/depth_camera.h"

namespace {
class ConstantPlaneCamera final : public ggtwin::DepthCamera {
 public:
  void configure(const ggtwin::PluginContext& ctx) override {
    depth_m_ = static_cast<float>(ctx.params.get_double("depth_m", 0.5));
  }
  [[nodiscard]] ggtwin::CameraIntrinsics intrinsics() const override {
    ggtwin::CameraIntrinsics K;
    K.fx = K.fy = 100.0;
    K.cx = K.cy = 4.0;
    K.width = K.height = 8;
    return K;
  }
  std::optional<ggtwin::DepthFrame> grab() override {
    ggtwin::DepthFrame f;
    f.intrinsics = intrinsics();
    f.image = ggtwin::DepthImage(8, 8, depth_m_);
    return f;
  }

 private:
  float depth_m_ = 0.5f;
};
}  // namespace

GGTWIN_REGISTER_PLUGIN(ConstantPlaneCamera, "test_constant_camera", "camera",
                       "test: constant plane")
