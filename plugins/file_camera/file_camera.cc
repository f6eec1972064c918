// Camera "file_camera": plays back depth images from a folder (float32 TIFF metres,
// 16-bit PNG depth units, or .npy metres), in file-name order, at a fixed rate on the
// run's clock, each stamped and posed where the camera's mount was at that time.
#include <algorithm>
#include <mutex>
#include <vector>

#include "ggtwin/depth_camera.h"
#include "ggtwin/depth_io.h"
#include "ggtwin/error.h"

namespace {

class FileCamera final : public ggtwin::DepthCamera {
 public:
  void configure(const ggtwin::PluginContext& ctx) override {
    const auto& p = ctx.params;
    folder_ = p.get_path("folder", ggtwin::kRequired,
                         "folder of depth images (.tiff, .png, .npy), played in name order");
    const std::string suffix =
        p.get_string("suffix", "", "only files whose names end in this; empty: every depth file");
    rate_hz_ = p.get_double("rate_hz", 30.0, "frame rate on the run's clock");
    loop_ = p.get_bool("loop", true, "start again after the last file; false: no frames after it");
    read_options_.png_depth_scale_m =
        p.get_double("png_depth_scale_m", 0.001, "metres per unit of a 16-bit PNG's depth");
    if (!(rate_hz_ > 0.0)) p.fail("rate_hz", "must be positive");
    if (const auto file =
            p.get_path_opt("intrinsics", "intrinsics JSON file, instead of fx, fy, cx, cy")) {
      intrinsics_ = ggtwin::load_intrinsics_json(*file);
    } else {
      const char* unless = "required unless intrinsics is given";
      intrinsics_.fx = p.get_double("fx", ggtwin::kRequired, {"focal length along x", unless});
      intrinsics_.fy = p.get_double("fy", ggtwin::kRequired, {"focal length along y", unless});
      intrinsics_.cx = p.get_double("cx", ggtwin::kRequired, {"principal point, column", unless});
      intrinsics_.cy = p.get_double("cy", ggtwin::kRequired, {"principal point, row", unless});
    }
    if (p.describing()) return;  // describe mode: no files read
    std::error_code ec;
    if (!std::filesystem::is_directory(folder_, ec))
      p.fail("folder", "not a folder: " + folder_.string());
    for (const auto& e : std::filesystem::directory_iterator(folder_, ec)) {
      const std::string name = e.path().filename().string();
      const std::string ext = e.path().extension().string();
      const bool depth_type = ext == ".tiff" || ext == ".tif" || ext == ".png" || ext == ".npy";
      const bool matches =
          suffix.empty() || (name.size() >= suffix.size() &&
                             name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0);
      if (e.is_regular_file() && depth_type && matches) files_.push_back(e.path());
    }
    std::sort(files_.begin(), files_.end());
    if (files_.empty())
      p.fail("folder", "no depth images (" +
                           (suffix.empty() ? std::string(".tiff/.png/.npy") : suffix) + ") in " +
                           folder_.string());
    // Size comes from the first image; every later one must match it.
    const ggtwin::DepthImage first = ggtwin::read_depth_image(files_.front(), read_options_);
    if (intrinsics_.width == 0) {
      intrinsics_.width = first.width;
      intrinsics_.height = first.height;
    }
    if (first.width != intrinsics_.width || first.height != intrinsics_.height) {
      p.fail("intrinsics", "intrinsics are " + std::to_string(intrinsics_.width) + "x" +
                               std::to_string(intrinsics_.height) + " but " +
                               files_.front().string() + " is " + std::to_string(first.width) +
                               "x" + std::to_string(first.height));
    }
    if (!intrinsics_.valid()) p.fail("fx", "intrinsics need positive fx and fy");
    clock_ = ctx.clock;
  }
  void activate() override {
    next_index_ = 0;
    next_time_s_ = clock_->now_s();
  }

  [[nodiscard]] ggtwin::CameraIntrinsics intrinsics() const override { return intrinsics_; }

  void set_mount_pose(const Eigen::Isometry3d& T_base_camera) override {
    std::lock_guard lock(mutex_);
    T_base_camera_ = T_base_camera;
  }

  std::optional<ggtwin::DepthFrame> grab() override {
    const double now = clock_->now_s();
    if (now + 1e-9 < next_time_s_) return std::nullopt;
    if (next_index_ >= files_.size()) {
      if (!loop_) return std::nullopt;
      next_index_ = 0;
    }
    ggtwin::DepthFrame f;
    f.image = load(next_index_);
    if (f.image.width != intrinsics_.width || f.image.height != intrinsics_.height) {
      throw ggtwin::InputError(files_[next_index_].string() +
                               ": image size differs from the first image");
    }
    f.intrinsics = intrinsics_;
    f.stamp_s = now;
    f.sequence = sequence_++;
    {
      std::lock_guard lock(mutex_);
      f.T_base_camera = T_base_camera_;
    }
    ++next_index_;
    next_time_s_ += 1.0 / rate_hz_;
    return f;
  }

 private:
  // Decoded once: looping playback should cost no more than the first pass.
  const ggtwin::DepthImage& load(std::size_t index) {
    if (cache_.size() != files_.size()) cache_.resize(files_.size());
    if (!cache_[index]) cache_[index] = ggtwin::read_depth_image(files_[index], read_options_);
    return *cache_[index];
  }

  std::vector<std::optional<ggtwin::DepthImage>> cache_;
  std::filesystem::path folder_;
  std::vector<std::filesystem::path> files_;
  ggtwin::DepthReadOptions read_options_;
  ggtwin::CameraIntrinsics intrinsics_;
  double rate_hz_ = 30.0;
  bool loop_ = true;
  const ggtwin::Clock* clock_ = nullptr;
  std::size_t next_index_ = 0;
  double next_time_s_ = 0.0;
  std::uint64_t sequence_ = 0;
  std::mutex mutex_;
  Eigen::Isometry3d T_base_camera_ = Eigen::Isometry3d::Identity();
};

}  // namespace

GGTWIN_REGISTER_PLUGIN(
    FileCamera, "file_camera", "camera",
    "plays back depth images (TIFF m, PNG mm, NPY m) from a folder at a fixed rate")
