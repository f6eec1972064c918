// Camera "realsense_camera": an Intel RealSense SR300 (or any librealsense2 depth camera)
// through the librealsense2 C API, loaded at run time. Streams Z16 depth, converts it to
// metres with the sensor's own depth unit (the SR300's default is 1/8 mm, not 1 mm) and
// takes the intrinsics from the device.
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <mutex>
#include <stdexcept>

#include "ggtwin/depth_camera.h"
#include "ggtwin/error.h"
#include "rs2_library.h"

namespace {

using ggtwin::realsense::Rs2Library;

class RealsenseCamera final : public ggtwin::DepthCamera {
 public:
  ~RealsenseCamera() override { release(); }

  void configure(const ggtwin::PluginContext& ctx) override {
    const auto& p = ctx.params;
    const std::string library = p.get_string("library", "librealsense2.so.2",
                                             "the librealsense2 library, loaded at run time");
    width_ = static_cast<int>(p.get_int("width", 640, "depth stream width"));
    height_ = static_cast<int>(p.get_int("height", 480, "depth stream height"));
    fps_ = static_cast<int>(p.get_int("fps", 30, "depth stream frame rate (frames per second)"));
    const double startup_timeout_s =
        p.get_double("startup_timeout_s", 5.0, "configure fails without a first frame by then");
    frame_timeout_s_ =
        p.get_double("frame_timeout_s", 1.0, "a run fails when no new frame came for this long");
    if (width_ <= 0 || height_ <= 0) p.fail("width", "width and height must be positive");
    if (fps_ <= 0) p.fail("fps", "must be positive");
    if (!(startup_timeout_s > 0.0)) p.fail("startup_timeout_s", "must be positive");
    if (!(frame_timeout_s_ > 0.0)) p.fail("frame_timeout_s", "must be positive");
    clock_ = ctx.clock;
    if (p.describing()) return;  // describe mode: the camera is not opened
    try {
      open(library, startup_timeout_s);
    } catch (...) {
      release();
      throw;
    }
  }

  void activate() override { last_frame_s_ = clock_->now_s(); }
  void cleanup() override { release(); }

  [[nodiscard]] ggtwin::CameraIntrinsics intrinsics() const override { return intrinsics_; }

  void set_mount_pose(const Eigen::Isometry3d& T_base_camera) override {
    std::lock_guard lock(mutex_);
    T_base_camera_ = T_base_camera;
  }

  std::optional<ggtwin::DepthFrame> grab() override {
    if (pipe_ == nullptr) throw std::runtime_error("realsense_camera: not streaming");
    rs2_frame* frames = nullptr;
    rs2_error* e = nullptr;
    const int got = rs2_->rs2_pipeline_poll_for_frames(pipe_, &frames, &e);
    rs2_->check(e, "rs2_pipeline_poll_for_frames");
    const double now_s = clock_->now_s();
    if (got == 0 || frames == nullptr) {
      if (now_s - last_frame_s_ > frame_timeout_s_) {
        throw std::runtime_error("realsense_camera: no depth frame for " +
                                 std::to_string(now_s - last_frame_s_) +
                                 " s (camera unplugged or stalled?)");
      }
      return std::nullopt;
    }
    FrameRef set(*rs2_, frames);
    ggtwin::DepthFrame f;
    f.image = to_metres(set.get());
    f.intrinsics = intrinsics_;
    f.stamp_s = now_s;
    f.sequence = sequence_++;
    {
      std::lock_guard lock(mutex_);
      f.T_base_camera = T_base_camera_;
    }
    last_frame_s_ = now_s;
    return f;
  }

 private:
  // Owns one rs2_frame reference.
  class FrameRef {
   public:
    FrameRef(const Rs2Library& rs2, rs2_frame* f) : rs2_(rs2), f_(f) {}
    FrameRef(const FrameRef&) = delete;
    FrameRef& operator=(const FrameRef&) = delete;
    ~FrameRef() {
      if (f_ != nullptr) rs2_.rs2_release_frame(f_);
    }
    [[nodiscard]] rs2_frame* get() const { return f_; }

   private:
    const Rs2Library& rs2_;
    rs2_frame* f_;
  };

  void open(const std::string& library, double startup_timeout_s) {
    rs2_ = std::make_unique<Rs2Library>(library);
    rs2_error* e = nullptr;
    // Asking for the runtime's own API version: we use only long-stable calls.
    const int api = rs2_->rs2_get_api_version(&e);
    rs2_->check(e, "rs2_get_api_version");
    ctx_ = rs2_->rs2_create_context(api, &e);
    rs2_->check(e, "rs2_create_context");
    rs2_device_list* list = rs2_->rs2_query_devices(ctx_, &e);
    rs2_->check(e, "rs2_query_devices");
    const int count = rs2_->rs2_get_device_count(list, &e);
    rs2_->rs2_delete_device_list(list);
    rs2_->check(e, "rs2_get_device_count");
    if (count <= 0) {
      throw ggtwin::InputError("realsense_camera: no RealSense camera connected (" +
                               rs2_->lib.path() + " found none)");
    }
    config_ = rs2_->rs2_create_config(&e);
    rs2_->check(e, "rs2_create_config");
    rs2_->rs2_config_enable_stream(config_, RS2_STREAM_DEPTH, 0, width_, height_, RS2_FORMAT_Z16,
                                   fps_, &e);
    rs2_->check(e, "rs2_config_enable_stream");
    pipe_ = rs2_->rs2_create_pipeline(ctx_, &e);
    rs2_->check(e, "rs2_create_pipeline");
    profile_ = rs2_->rs2_pipeline_start_with_config(pipe_, config_, &e);
    rs2_->check(e, "rs2_pipeline_start_with_config");
    started_ = true;
    // The first frame tells the intrinsics and the depth unit of the running stream.
    rs2_frame* frames = rs2_->rs2_pipeline_wait_for_frames(
        pipe_, static_cast<unsigned>(startup_timeout_s * 1000.0), &e);
    rs2_->check(e, "rs2_pipeline_wait_for_frames");
    FrameRef set(*rs2_, frames);
    FrameRef depth(*rs2_, first_depth(set.get()));
    const rs2_stream_profile* sp = rs2_->rs2_get_frame_stream_profile(depth.get(), &e);
    rs2_->check(e, "rs2_get_frame_stream_profile");
    rs2_intrinsics in{};
    rs2_->rs2_get_video_stream_intrinsics(sp, &in, &e);
    rs2_->check(e, "rs2_get_video_stream_intrinsics");
    intrinsics_.fx = in.fx;
    intrinsics_.fy = in.fy;
    intrinsics_.cx = in.ppx;
    intrinsics_.cy = in.ppy;
    intrinsics_.width = in.width;
    intrinsics_.height = in.height;
    for (int i = 0; i < 5; ++i) intrinsics_.distortion[static_cast<std::size_t>(i)] = in.coeffs[i];
    if (!intrinsics_.valid()) {
      throw ggtwin::InputError("realsense_camera: the device reported invalid intrinsics");
    }
    rs2_sensor* sensor = rs2_->rs2_get_frame_sensor(depth.get(), &e);
    rs2_->check(e, "rs2_get_frame_sensor");
    const float scale = rs2_->rs2_get_depth_scale(sensor, &e);
    rs2_->rs2_delete_sensor(sensor);
    rs2_->check(e, "rs2_get_depth_scale");
    if (!(scale > 0.0f) || !std::isfinite(scale)) {
      throw ggtwin::InputError("realsense_camera: the device reported a bad depth scale");
    }
    depth_scale_m_ = scale;
  }

  // A new reference to the frameset's first frame (only depth is enabled).
  rs2_frame* first_depth(rs2_frame* set) const {
    rs2_error* e = nullptr;
    const int n = rs2_->rs2_embedded_frames_count(set, &e);
    rs2_->check(e, "rs2_embedded_frames_count");
    if (n < 1) throw std::runtime_error("realsense_camera: an empty frameset");
    rs2_frame* f = rs2_->rs2_extract_frame(set, 0, &e);
    rs2_->check(e, "rs2_extract_frame");
    return f;
  }

  ggtwin::DepthImage to_metres(rs2_frame* set) const {
    FrameRef depth(*rs2_, first_depth(set));
    rs2_error* e = nullptr;
    const int w = rs2_->rs2_get_frame_width(depth.get(), &e);
    rs2_->check(e, "rs2_get_frame_width");
    const int h = rs2_->rs2_get_frame_height(depth.get(), &e);
    rs2_->check(e, "rs2_get_frame_height");
    const int stride = rs2_->rs2_get_frame_stride_in_bytes(depth.get(), &e);
    rs2_->check(e, "rs2_get_frame_stride_in_bytes");
    const auto* data = static_cast<const unsigned char*>(rs2_->rs2_get_frame_data(depth.get(), &e));
    rs2_->check(e, "rs2_get_frame_data");
    if (w != intrinsics_.width || h != intrinsics_.height || data == nullptr || stride < w * 2) {
      throw std::runtime_error("realsense_camera: frame of " + std::to_string(w) + "x" +
                               std::to_string(h) + " does not match the stream");
    }
    ggtwin::DepthImage img(w, h);
    const float nan = std::numeric_limits<float>::quiet_NaN();
    for (int r = 0; r < h; ++r) {
      const auto* row =
          reinterpret_cast<const std::uint16_t*>(data + static_cast<std::ptrdiff_t>(r) * stride);
      for (int c = 0; c < w; ++c) {
        // Zero is librealsense's "no depth".
        img.at(r, c) = row[c] == 0 ? nan : static_cast<float>(row[c] * depth_scale_m_);
      }
    }
    return img;
  }

  void release() {
    if (rs2_ == nullptr) return;
    if (pipe_ != nullptr && started_) {
      rs2_error* e = nullptr;
      rs2_->rs2_pipeline_stop(pipe_, &e);
      if (e != nullptr) rs2_->rs2_free_error(e);
    }
    if (profile_ != nullptr) rs2_->rs2_delete_pipeline_profile(profile_);
    if (pipe_ != nullptr) rs2_->rs2_delete_pipeline(pipe_);
    if (config_ != nullptr) rs2_->rs2_delete_config(config_);
    if (ctx_ != nullptr) rs2_->rs2_delete_context(ctx_);
    profile_ = nullptr;
    pipe_ = nullptr;
    config_ = nullptr;
    ctx_ = nullptr;
    started_ = false;
    rs2_.reset();
  }

  std::unique_ptr<Rs2Library> rs2_;
  rs2_context* ctx_ = nullptr;
  rs2_config* config_ = nullptr;
  rs2_pipeline* pipe_ = nullptr;
  rs2_pipeline_profile* profile_ = nullptr;
  bool started_ = false;
  int width_ = 640, height_ = 480, fps_ = 30;
  double frame_timeout_s_ = 1.0;
  double depth_scale_m_ = 0.001;
  double last_frame_s_ = 0.0;
  ggtwin::CameraIntrinsics intrinsics_;
  const ggtwin::Clock* clock_ = nullptr;
  std::uint64_t sequence_ = 0;
  std::mutex mutex_;
  Eigen::Isometry3d T_base_camera_ = Eigen::Isometry3d::Identity();
};

}  // namespace

GGTWIN_REGISTER_PLUGIN(RealsenseCamera, "realsense_camera", "camera",
                       "Intel RealSense SR300 depth through librealsense2 (loaded at run time)")
