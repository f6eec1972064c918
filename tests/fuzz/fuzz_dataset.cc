// The files of dataset folders, on arbitrary bytes (the first byte picks which): a
// ggtwin dataset's dataset.json and an image's grasps.json (beside a valid depth image),
// Cornell rectangles and point clouds, Jacquard grasp lists, a mask frame's
// intrinsics.json. Each is refused naming its file, or read into finite values.
#include <cmath>
#include <filesystem>

#include "fuzz_input.h"
#include "ggtwin/camera_intrinsics.h"
#include "ggtwin/dataset/cornell_files.h"
#include "ggtwin/dataset/ggtwin_format.h"
#include "ggtwin/dataset/jacquard_files.h"
#include "ggtwin/npy.h"

namespace fs = std::filesystem;
namespace ds = ggtwin::dataset;

namespace {

void check_rectangles(const std::vector<ggtwin::dataset::GraspRectangle>& rects) {
  for (const auto& r : rects) {
    if (!std::isfinite(r.u_px) || !std::isfinite(r.v_px) || !std::isfinite(r.angle_rad)) {
      std::abort();
    }
  }
}

// A dataset folder with one valid 4 x 4 depth image, the grasps file left to the input.
fs::path dataset_folder() {
  static const fs::path dir = [] {
    const fs::path d = ggtwin::fuzz::scratch_file("_dataset");
    fs::create_directories(d / "images");
    const std::vector<float> depth_m(16, 0.5f);
    ggtwin::write_npy(ds::ggtwin_depth_path(d, 0), {4, 4}, depth_m.data());
    return d;
  }();
  return dir;
}

void write_to(const fs::path& file, const std::uint8_t* data, std::size_t size) {
  std::ofstream(file, std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const int which = data[0] % 6;
  ++data;
  --size;
  ggtwin::fuzz::expect_refusal_or_success([&] {
    switch (which) {
      case 0: {
        const fs::path dir = dataset_folder();
        write_to(dir / "dataset.json", data, size);
        (void)ds::read_ggtwin_manifest(dir);
        break;
      }
      case 1: {
        const fs::path dir = dataset_folder();
        write_to(ds::ggtwin_grasps_path(dir, 0), data, size);
        const ds::GgtwinImage image = ds::read_ggtwin_image(dir, 0);
        for (const auto& g : image.grasps) check_rectangles({g.rect});
        break;
      }
      case 2:
        check_rectangles(
            ds::read_cornell_rectangles(ggtwin::fuzz::write_input(data, size, "cpos.txt")));
        break;
      case 3: {
        const ggtwin::DepthImage d =
            ds::read_cornell_point_cloud(ggtwin::fuzz::write_input(data, size, "pcd.txt"), 8, 6);
        if (d.depth_m.size() != 48u) std::abort();
        break;
      }
      case 4:
        check_rectangles(
            ds::read_jacquard_grasps(ggtwin::fuzz::write_input(data, size, "_grasps.txt")));
        break;
      default: {
        const ggtwin::CameraIntrinsics k =
            ggtwin::load_intrinsics_json(ggtwin::fuzz::write_input(data, size, "_intrinsics.json"));
        if (!(k.fx > 0.0) || !(k.fy > 0.0) || k.width <= 0 || k.height <= 0) std::abort();
        break;
      }
    }
  });
  return 0;
}
