// realsense_camera through a fake librealsense2 that serves depth files.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <thread>

#include "ggtwin/depth_camera.h"
#include "ggtwin/error.h"
#include "ggtwin/npy.h"
#include "hw_test_util.h"
#include "test_paths.h"

namespace ggtwin {
namespace {

using test::PluginUnderTest;
using test::ScopedEnv;

// Two 640x480 frames in metres: a ramp, with one invalid (zero) pixel.
std::filesystem::path write_frames(const std::string& name) {
  const auto dir = test::scratch_dir(name);
  for (int k = 0; k < 2; ++k) {
    std::vector<float> d(640 * 480);
    for (int r = 0; r < 480; ++r)
      for (int c = 0; c < 640; ++c)
        d[static_cast<std::size_t>(r * 640 + c)] = 0.3f + 0.0005f * c + 0.01f * k;
    d[0] = 0.0f;
    write_npy(dir / ("frame_" + std::to_string(k) + ".npy"), {480, 640}, d.data());
  }
  return dir;
}

std::string config(const std::string& library = GGTWIN_FAKE_RS2) {
  return "library: " + library + "\nstartup_timeout_s: 2\nframe_timeout_s: 0.5\n";
}

std::optional<DepthFrame> wait_frame(DepthCamera& cam) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (std::chrono::steady_clock::now() < deadline) {
    if (auto f = cam.grab()) return f;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return std::nullopt;
}

std::string configure_error(const std::string& yaml) {
  PluginUnderTest cam("realsense_camera", PluginKind::camera);
  try {
    cam.configure(yaml);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(RealsenseCamera, StreamsDepthInMetresWithTheDeviceScaleAndIntrinsics) {
  ScopedEnv dir("FAKE_RS2_DEPTH_DIR", write_frames("rs2_stream").string());
  ScopedEnv scale("FAKE_RS2_DEPTH_SCALE", "0.000125");
  PluginUnderTest cam("realsense_camera", PluginKind::camera);
  cam.configure(config());
  cam.managed->activate();
  auto& c = cam.as<DepthCamera>();
  const CameraIntrinsics in = c.intrinsics();
  EXPECT_EQ(in.width, 640);
  EXPECT_EQ(in.height, 480);
  EXPECT_NEAR(in.fx, 472.95, 1e-3);
  EXPECT_NEAR(in.cx, 310.21, 1e-3);
  EXPECT_NEAR(in.distortion[1], 0.2, 1e-6);
  const auto f = wait_frame(c);
  ASSERT_TRUE(f.has_value());
  // Configure consumed the first file's frame, so this is the second (k = 1), in
  // 1/8 mm units: within one unit of 0.3 m + 0.0005 m/px + 0.01 m.
  EXPECT_NEAR(f->image.at(10, 100), 0.3 + 0.0005 * 100 + 0.01, 0.00013);
  EXPECT_NEAR(f->image.at(10, 101) - f->image.at(10, 100), 0.0005, 0.00013);
  EXPECT_TRUE(std::isnan(f->image.at(0, 0)));
  EXPECT_EQ(f->intrinsics.fx, in.fx);
}

TEST(RealsenseCamera, MissingLibraryIsAClearError) {
  const std::string e = configure_error(config("/nonexistent/librealsense2.so.2"));
  EXPECT_NE(e.find("librealsense2 not found"), std::string::npos) << e;
}

TEST(RealsenseCamera, MissingSymbolIsAClearError) {
  const std::string e = configure_error(config(GGTWIN_FAKE_KINOVA));
  EXPECT_NE(e.find("lacks the function 'rs2_get_api_version'"), std::string::npos) << e;
}

TEST(RealsenseCamera, NoCameraIsAClearError) {
  ScopedEnv dir("FAKE_RS2_DEPTH_DIR", write_frames("rs2_nodev").string());
  ScopedEnv devices("FAKE_RS2_DEVICES", "0");
  const std::string e = configure_error(config());
  EXPECT_NE(e.find("no RealSense camera connected"), std::string::npos) << e;
}

TEST(RealsenseCamera, DeviceErrorsNameTheFailingFunction) {
  ScopedEnv dir("FAKE_RS2_DEPTH_DIR", write_frames("rs2_err").string());
  ScopedEnv fail("FAKE_RS2_FAIL", "rs2_pipeline_start_with_config");
  const std::string e = configure_error(config());
  EXPECT_NE(e.find("rs2_pipeline_start_with_config: injected failure"), std::string::npos) << e;
}

TEST(RealsenseCamera, AStalledStreamEndsWithAReason) {
  ScopedEnv dir("FAKE_RS2_DEPTH_DIR", write_frames("rs2_stall").string());
  ScopedEnv stop("FAKE_RS2_STOP_AFTER", "2");
  PluginUnderTest cam("realsense_camera", PluginKind::camera);
  cam.configure(config());
  cam.managed->activate();
  auto& c = cam.as<DepthCamera>();
  ASSERT_TRUE(wait_frame(c).has_value());
  std::string reason;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (reason.empty() && std::chrono::steady_clock::now() < deadline) {
    try {
      (void)c.grab();
    } catch (const std::runtime_error& e) {
      reason = e.what();
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  EXPECT_NE(reason.find("no depth frame for"), std::string::npos) << reason;
}

}  // namespace
}  // namespace ggtwin
