#include "eval_masks.h"

#include <filesystem>
#include <iomanip>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "detector_session.h"
#include "ggtwin/atomic_file.h"
#include "ggtwin/dataset/mask_frames.h"
#include "ggtwin/error.h"
#include "ggtwin/grasp_on_mask.h"
#include "ggtwin/progress_meter.h"
#include "grasp_overlay.h"

namespace ggtwin::cli {
namespace {

namespace fs = std::filesystem;

struct Tally {
  int total = 0, hits = 0, hits_top = 0, fits = 0;
  [[nodiscard]] nlohmann::json to_json() const {
    return {{"total", total},
            {"hits", hits},
            {"hits_top_k", hits_top},
            {"fits", fits},
            {"hit_rate", total > 0 ? static_cast<double>(hits) / total : 0.0}};
  }
  void add(bool hit, bool hit_top, bool fit) {
    ++total;
    hits += hit ? 1 : 0;
    hits_top += hit_top ? 1 : 0;
    fits += fit ? 1 : 0;
  }
};

nlohmann::json nullable(double x) { return std::isfinite(x) ? nlohmann::json(x) : nullptr; }

nlohmann::json grasp_json(const ImageGrasp& g, const GraspOnMask& s) {
  return {{"u_px", g.u_px},
          {"v_px", g.v_px},
          {"angle_rad", g.angle_rad},
          {"width_px", g.width_px},
          {"quality", g.quality},
          {"distance_px", nullable(s.distance_px)},
          {"on_object", s.on_object},
          {"object_extent_m", nullable(s.object_extent_m)},
          {"fits", s.fits}};
}

std::string detector_params(const MaskEvalArgs& a) {
  std::ostringstream p;
  p << "crop_px: " << a.crop_px << "\ntop_k: " << a.top << "\nthreads: " << a.threads << "\n";
  if (!a.model.empty()) p << "model: \"" << a.model << "\"\n";
  return p.str();
}

}  // namespace

int run_mask_eval(const MaskEvalArgs& a) {
  if (!(a.opening_m > 0.0)) throw InputError("--opening-m must be positive");
  const std::vector<fs::path> dirs = dataset::list_mask_frames(a.dir);
  // Every frame is read and checked before the first detection: bad input stops the run
  // before any result is written.
  std::vector<dataset::MaskFrame> frames;
  frames.reserve(dirs.size());
  for (const fs::path& d : dirs) frames.push_back(dataset::read_mask_frame(d));
  if (!a.out_dir.empty()) {
    std::error_code ec;
    fs::create_directories(a.out_dir, ec);
    if (ec) throw InputError(a.out_dir + ": cannot create folder: " + ec.message());
  }

  DetectorSession session("ggcnn", detector_params(a));
  GraspOnMaskOptions options;
  options.tolerance_px = a.tolerance_px;
  options.opening_m = a.opening_m;
  Tally all;
  std::map<std::string, Tally> groups;
  nlohmann::json frames_json = nlohmann::json::array();
  // Progress on stderr, except under --json, whose readers often take both streams.
  std::ostringstream quiet;
  ProgressMeter progress(a.json ? static_cast<std::ostream&>(quiet) : std::cerr, "eval",
                         static_cast<std::int64_t>(frames.size()));
  std::int64_t done = 0;
  for (const dataset::MaskFrame& f : frames) {
    DepthFrame frame;
    frame.image = f.depth;
    frame.intrinsics = f.intrinsics;
    const Detection det = session.detector().detect(frame);
    nlohmann::json grasps = nlohmann::json::array();
    bool hit = false, hit_top = false, fit = false;
    for (std::size_t i = 0; i < det.image_grasps.size(); ++i) {
      const GraspOnMask s =
          score_grasp_on_mask(f.depth, f.intrinsics, f.mask, det.image_grasps[i], options);
      if (i == 0) {
        hit = s.on_object;
        fit = s.fits;
      }
      hit_top = hit_top || s.on_object;
      grasps.push_back(grasp_json(det.image_grasps[i], s));
    }
    all.add(hit, hit_top, fit);
    groups[f.group].add(hit, hit_top, fit);
    frames_json.push_back({{"name", f.name},
                           {"group", f.group},
                           {"hit", hit},
                           {"hit_top_k", hit_top},
                           {"fits", fit},
                           {"grasps", grasps}});
    if (!a.out_dir.empty()) {
      write_grasp_overlay(fs::path(a.out_dir) / (f.name + ".png"), f.depth, det, &f.mask,
                          f.name + (hit ? "  best grasp on the object" : "  best grasp misses"));
    }
    progress.update(++done, std::to_string(all.hits) + " hits");
  }

  progress.finish(std::to_string(all.hits) + " hits");
  nlohmann::json groups_json = nlohmann::json::object();
  for (const auto& [name, t] : groups) groups_json[name] = t.to_json();
  nlohmann::json out = all.to_json();
  out["model"] = a.model.empty() ? "default" : a.model;
  out["dataset"] = "masks:" + a.dir;
  out["tolerance_px"] = a.tolerance_px;
  out["opening_m"] = a.opening_m;
  out["top_k"] = a.top;
  out["crop_px"] = a.crop_px;
  out["groups"] = groups_json;
  out["frames"] = frames_json;
  if (!a.out_dir.empty()) write_text_atomically(fs::path(a.out_dir) / "results.json", out.dump(2));

  if (a.json) {
    std::cout << out.dump(2) << "\n";
    return kExitOk;
  }
  for (const nlohmann::json& f : frames_json) {
    std::cout << (f["hit"].get<bool>() ? "hit    " : "miss   ") << std::left << std::setw(20)
              << f["name"].get<std::string>() << (f["hit_top_k"].get<bool>() ? " top-k hit" : "")
              << (f["fits"].get<bool>() ? "  fits" : "") << "\n";
  }
  for (const auto& [name, t] : groups) {
    std::cout << "group " << name << ": " << t.hits << " / " << t.total << " best grasp on object, "
              << t.hits_top << " in the top " << a.top << ", " << t.fits << " fit\n";
  }
  std::cout << "all: " << all.hits << " / " << all.total << " best grasp on object (within "
            << a.tolerance_px << " px), " << all.hits_top << " in the top " << a.top << ", "
            << all.fits << " fit a " << a.opening_m * 1000.0 << " mm opening\n";
  return kExitOk;
}

}  // namespace ggtwin::cli
