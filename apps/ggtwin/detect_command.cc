// `ggtwin detect --depth FILE ...`: one depth image through the GG-CNN detector plugin.
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "commands.h"
#include "detector_session.h"
#include "ggtwin/camera_intrinsics.h"
#include "ggtwin/depth_io.h"
#include "ggtwin/error.h"
#include "ggtwin/npy.h"
#include "grasp_overlay.h"

namespace ggtwin::cli {
namespace {

struct DetectArgs {
  std::string depth, model, arch, intrinsics, dump_maps, overlay;
  int crop = 400;
  int top = 3;
  double depth_scale = 0.001;
  bool json = false;
};

void dump(const std::filesystem::path& dir, const std::string& name, const std::vector<float>& v,
          int size) {
  write_npy(dir / (name + ".npy"), {size, size}, v.data());
}

int run_detect(const DetectArgs& a) {
  DepthReadOptions read;
  read.png_depth_scale_m = a.depth_scale;
  DepthFrame frame;
  frame.image = read_depth_image(a.depth, read);
  frame.intrinsics = a.intrinsics.empty() ? sr300_intrinsics(frame.image.width, frame.image.height)
                                          : load_intrinsics_json(a.intrinsics);
  if (frame.intrinsics.width != frame.image.width ||
      frame.intrinsics.height != frame.image.height) {
    throw InputError(a.intrinsics + ": intrinsics are for " +
                     std::to_string(frame.intrinsics.width) + "x" +
                     std::to_string(frame.intrinsics.height) + ", the depth image is " +
                     std::to_string(frame.image.width) + "x" + std::to_string(frame.image.height));
  }
  std::ostringstream params;
  params << "crop_px: " << a.crop << "\ntop_k: " << a.top << "\n";
  if (!a.model.empty()) params << "model: \"" << a.model << "\"\n";
  if (!a.arch.empty()) params << "arch: " << a.arch << "\n";
  DetectorSession session("ggcnn", params.str());
  const Detection det = session.detector().detect(frame);

  if (!a.dump_maps.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(a.dump_maps, ec);
    if (ec) throw InputError(a.dump_maps + ": cannot create folder");
    const int n = det.raw.size;
    dump(a.dump_maps, "raw_q", det.raw.q, n);
    dump(a.dump_maps, "raw_cos", det.raw.cos2phi, n);
    dump(a.dump_maps, "raw_sin", det.raw.sin2phi, n);
    dump(a.dump_maps, "raw_width", det.raw.width, n);
    dump(a.dump_maps, "q", det.map.quality, det.map.size);
    dump(a.dump_maps, "angle", det.map.angle_rad, det.map.size);
    dump(a.dump_maps, "width", det.map.width_px, det.map.size);
  }
  if (!a.overlay.empty()) write_grasp_overlay(a.overlay, frame.image, det);

  if (a.json) {
    nlohmann::json out;
    out["grasps"] = nlohmann::json::array();
    for (std::size_t i = 0; i < det.image_grasps.size(); ++i) {
      const ImageGrasp& g = det.image_grasps[i];
      const Eigen::Vector3d p = det.world_grasps[i].position_m;  // T_base_camera = I
      out["grasps"].push_back({{"row", g.v_px},
                               {"col", g.u_px},
                               {"angle", g.angle_rad},
                               {"width_px", g.width_px},
                               {"quality", g.quality},
                               {"camera_xyz_m", {p.x(), p.y(), p.z()}}});
    }
    out["stage_ms"] = det.stage_ms;
    std::cout << out.dump(2) << "\n";
  } else {
    for (std::size_t i = 0; i < det.image_grasps.size(); ++i) {
      const ImageGrasp& g = det.image_grasps[i];
      const Eigen::Vector3d p = det.world_grasps[i].position_m;
      std::cout << "grasp " << i << ": row " << g.v_px << " col " << g.u_px << " angle "
                << g.angle_rad << " rad width " << g.width_px << " px quality " << g.quality
                << " camera xyz " << p.transpose() << " m\n";
    }
    std::cout << "latency: " << det.stage_ms.at("total") << " ms (network "
              << det.stage_ms.at("network") << " ms)\n";
  }
  return 0;
}

}  // namespace

void add_detect_command(CLI::App& app, Runner& run) {
  auto* cmd = app.add_subcommand("detect", "Grasps from one depth image with GG-CNN");
  auto a = std::make_shared<DetectArgs>();
  cmd->add_option("--depth", a->depth,
                  "Depth image: float32 TIFF (m), 16-bit PNG (see --depth-scale) or .npy (m)")
      ->required();
  cmd->add_option("--model", a->model,
                  "Weights: .ggcnn, official PyTorch .pt or Keras .hdf5 (default: the shipped "
                  "plugins/ggcnn/models/ggcnn_twin.ggcnn; GG-CNN2: the official weights "
                  "from the shared data)");
  cmd->add_option("--arch", a->arch, "ggcnn or ggcnn2 (checked against the file)")
      ->check(CLI::IsMember({"ggcnn", "ggcnn2"}));
  cmd->add_option("--crop", a->crop,
                  "Square crop side in input pixels before resizing to 300 (image side = no crop)")
      ->capture_default_str()
      ->check(CLI::Range(1, 1 << 20));
  cmd->add_option("--intrinsics", a->intrinsics,
                  "Intrinsics JSON (fx, fy, cx|ppx, cy|ppy, width, height); default: SR300 scaled "
                  "to the image");
  cmd->add_option("--top", a->top, "Number of grasps")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000));
  cmd->add_option("--depth-scale", a->depth_scale, "Metres per unit of a 16-bit PNG")
      ->capture_default_str()
      ->check(CLI::Range(1e-9, 1e3));
  cmd->add_option("--dump-maps", a->dump_maps,
                  "Write raw_{q,cos,sin,width}.npy and q/angle/width.npy here");
  cmd->add_option("--overlay", a->overlay,
                  "Write a PNG of the depth with the grasps, and the Q map");
  cmd->add_flag("--json", a->json,
                "Print {\"grasps\": [{row, col, angle, width_px, quality, camera_xyz_m}]}");
  cmd->callback([&run, a] { run = [a] { return run_detect(*a); }; });
}

}  // namespace ggtwin::cli
