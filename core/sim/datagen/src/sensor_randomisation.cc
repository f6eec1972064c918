#include "ggtwin/sim/datagen/sensor_randomisation.h"

#include <algorithm>
#include <cmath>

#include "ggtwin/error.h"

namespace ggtwin::sim::datagen {
namespace {

CameraIntrinsics k640(double fx, double fy, double cx, double cy) {
  CameraIntrinsics k;
  k.fx = fx;
  k.fy = fy;
  k.cx = cx;
  k.cy = cy;
  k.width = 640;
  k.height = 480;
  return k;
}

std::vector<CameraClass> make_classes() {
  const Sr300Options sr300;
  return {
      // The SR300 as the simulated camera plugin models it (sr300_model.h,
      // camera_intrinsics.h).
      CameraClass{.name = "sr300",
                  .intrinsics = sr300_intrinsics(640, 480),
                  .depth_unit_m = sr300.depth_unit_m,
                  .min_range_m = sr300.min_range_m,
                  .max_range_m = sr300.max_range_m,
                  .noise_sigma_base_m = sr300.noise_sigma_base_m,
                  .noise_sigma_quadratic_per_m2 = sr300.noise_sigma_quadratic_per_m2,
                  .emitter_baseline_m = sr300.emitter_baseline_m},
      // D415/D435 depth aligned to colour at 640x480: the intrinsics of the shared real
      // table frames (fx 616.4); 50 mm stereo baseline (D435), whose left imager alone
      // sees a band fx b / z wide at the image's left edge; 0.1 mm units and noise 0.1 mm
      // + 0.3 mm per m^2, as `--sensor-stats` measures on those frames (0.15 mm at
      // 0.4-0.5 m, 0.31 mm at 0.9 m; the raw stream's 1 mm units and Intel's
      // z^2 * 0.08 px / (fx b) figure are coarser than what these processed frames hold).
      CameraClass{.name = "d435",
                  .intrinsics = k640(616.4, 616.2, 310.3, 236.6),
                  .depth_unit_m = 0.0001,
                  .min_range_m = 0.17,
                  .max_range_m = 3.0,
                  .noise_sigma_base_m = 0.0001,
                  .noise_sigma_quadratic_per_m2 = 0.0003,
                  .emitter_baseline_m = 0.05,
                  .stereo_left_band = true},
      // PrimeSense Carmine / Kinect-class structured light: fx 570.3 at 640x480 (OpenNI's
      // default), 1 mm units, 0.35 m minimum range, 75 mm projector baseline; axial noise
      // 1.2 mm + 1.9 mm (z - 0.4 m)^2 per m^2 (Nguyen, Izadi and Lovell 2012), taken here
      // as the model's base + z^2 form.
      CameraClass{.name = "primesense",
                  .intrinsics = k640(570.3, 570.3, 319.5, 239.5),
                  .depth_unit_m = 0.001,
                  .min_range_m = 0.35,
                  .max_range_m = 3.5,
                  .noise_sigma_base_m = 0.0012,
                  .noise_sigma_quadratic_per_m2 = 0.0019,
                  .emitter_baseline_m = 0.075},
      // F200 depth registered to its colour camera: the intrinsics of the shared real bin
      // frames (fx 615.2), 0.1 mm units as they were decoded, 0.2-1.2 m range; the depth
      // camera's ~475 px focal length makes a colour/depth ratio of ~1.3. Noise 0.3 mm +
      // 0.55 mm per m^2, as `--sensor-stats` measures on those frames (0.37-0.50 mm at
      // 0.4-0.7 m).
      CameraClass{.name = "f200",
                  .intrinsics = k640(615.2, 615.2, 298.4, 247.5),
                  .depth_unit_m = 0.0001,
                  .min_range_m = 0.2,
                  .max_range_m = 1.2,
                  .noise_sigma_base_m = 0.0003,
                  .noise_sigma_quadratic_per_m2 = 0.00055,
                  .emitter_baseline_m = 0.02,
                  .registration_scale = 1.3},
  };
}

CameraIntrinsics scaled(const CameraIntrinsics& k, int width_px, int height_px) {
  CameraIntrinsics out = k;
  const double sx = static_cast<double>(width_px) / k.width,
               sy = static_cast<double>(height_px) / k.height;
  out.fx *= sx;
  out.cx *= sx;
  out.fy *= sy;
  out.cy *= sy;
  out.width = width_px;
  out.height = height_px;
  return out;
}

// Target indices of an axis of n pixels that no source pixel lands on, for a source grid
// `scale` times coarser mapped by rounding (i * scale + offset).
std::vector<bool> axis_holes(int n, double scale, double offset) {
  std::vector<bool> hit(static_cast<std::size_t>(n), false);
  const int sources = static_cast<int>(std::ceil(n / scale)) + 2;
  for (int i = -1; i < sources; ++i) {
    const long t = std::lround(i * scale + offset);
    if (t >= 0 && t < n) hit[static_cast<std::size_t>(t)] = true;
  }
  std::vector<bool> hole(hit.size());
  for (std::size_t i = 0; i < hit.size(); ++i) hole[i] = !hit[i];
  return hole;
}

}  // namespace

const std::vector<CameraClass>& camera_classes() {
  static const std::vector<CameraClass> classes = make_classes();
  return classes;
}

const CameraClass& camera_class(const std::string& name) {
  for (const CameraClass& c : camera_classes())
    if (c.name == name) return c;
  throw InputError("unknown camera class '" + name + "' (sr300, d435, primesense or f200)");
}

std::vector<bool> registration_holes(int width_px, int height_px, double scale) {
  const std::vector<bool> cols = axis_holes(width_px, scale, 0.0),
                          rows = axis_holes(height_px, scale, 0.0);
  std::vector<bool> out(static_cast<std::size_t>(width_px) * height_px);
  for (int v = 0; v < height_px; ++v)
    for (int u = 0; u < width_px; ++u)
      out[static_cast<std::size_t>(v) * width_px + u] =
          rows[static_cast<std::size_t>(v)] || cols[static_cast<std::size_t>(u)];
  return out;
}

DrawnSensor draw_sensor(const SensorRandomisationOptions& o, const Sr300Options& base, int width_px,
                        int height_px, double aim_depth_m, Rng& rng) {
  DrawnSensor d;
  d.camera = base;
  d.intrinsics = sr300_intrinsics(width_px, height_px);
  if (!o.enabled) return d;
  if (o.classes.empty()) throw InputError("sensor randomisation: no camera class to draw");
  std::vector<const CameraClass*> eligible;
  for (const std::string& name : o.classes) {
    const CameraClass& k = camera_class(name);
    if (k.min_range_m + o.min_range_room_m <= aim_depth_m) eligible.push_back(&k);
  }
  // One draw whatever is eligible, uniform over the eligible classes (none: the SR300,
  // the class with the shortest minimum range).
  const auto pick =
      static_cast<std::size_t>(rng.uniform01() * static_cast<double>(eligible.size()));
  const CameraClass& c =
      eligible.empty() ? camera_class("sr300") : *eligible[std::min(pick, eligible.size() - 1)];
  d.class_name = c.name;
  d.stereo_left_band = c.stereo_left_band;
  d.intrinsics = scaled(c.intrinsics, width_px, height_px);
  d.camera.depth_unit_m = c.depth_unit_m;
  d.camera.min_range_m = c.min_range_m;
  d.camera.max_range_m = c.max_range_m;
  d.camera.noise_sigma_base_m = c.noise_sigma_base_m;
  d.camera.noise_sigma_quadratic_per_m2 = c.noise_sigma_quadratic_per_m2;
  d.camera.emitter_baseline_m = rng.chance(0.5) ? c.emitter_baseline_m : -c.emitter_baseline_m;
  // Every draw is made whether or not it is used, so that one option does not shift the
  // others' draws.
  const bool cutoff = rng.chance(o.cutoff_probability);
  const double cutoff_m = aim_depth_m * rng.uniform(o.cutoff_min_ratio, o.cutoff_max_ratio);
  if (cutoff)
    d.camera.max_range_m =
        std::max(d.camera.min_range_m + 0.05, std::min(d.camera.max_range_m, cutoff_m));
  const bool registered = rng.chance(o.registration_probability);
  const double scale = rng.uniform(o.registration_scale_min, o.registration_scale_max);
  if (c.registration_scale > 0.0)
    d.registration_scale = c.registration_scale;
  else if (registered)
    d.registration_scale = scale;
  d.patches = rng.uniform_int(0, std::max(0, o.max_patches));
  d.flying_fraction = rng.uniform(0.0, o.flying_max_fraction);
  d.artefact_seed = rng.fork();
  return d;
}

DepthImage apply_drawn_sensor(const RenderedDepth& clean, const DrawnSensor& s,
                              const SensorRandomisationOptions& o, std::uint64_t seed) {
  DepthImage out = apply_sr300_model(clean, s.intrinsics, s.camera, seed, 0);
  if (!o.enabled) return out;
  const int W = out.width, H = out.height;
  Rng rng(s.artefact_seed);
  const float nan = std::numeric_limits<float>::quiet_NaN();

  // Flying pixels first: they read the clean surfaces either side of an edge.
  if (s.flying_fraction > 0.0) {
    for (int v = 0; v < H; ++v) {
      for (int u = 1; u + 1 < W; ++u) {
        if (DepthImage::valid(out.at(v, u))) continue;
        const float a = clean.depth.at(v, u - 1), b = clean.depth.at(v, u + 1),
                    z = clean.depth.at(v, u);
        if (!DepthImage::valid(a) || !DepthImage::valid(b) || !DepthImage::valid(z)) continue;
        if (std::abs(a - b) < 0.01f) continue;
        if (z < s.camera.min_range_m || z > s.camera.max_range_m) continue;
        if (!rng.chance(s.flying_fraction)) continue;
        const double t = rng.uniform(0.15, 0.85);
        out.at(v, u) = static_cast<float>(t * a + (1.0 - t) * b);
      }
    }
  }

  if (s.stereo_left_band) {
    // The left imager's view that the right one cannot see: u < fx b / z.
    const double fb = s.intrinsics.fx * std::abs(s.camera.emitter_baseline_m);
    for (int v = 0; v < H; ++v) {
      for (int u = 0; u < W; ++u) {
        const float z = clean.depth.at(v, u);
        if (DepthImage::valid(z) && u < fb / z) out.at(v, u) = nan;
      }
    }
  }

  if (s.registration_scale > 0.0) {
    const double offset_u = rng.uniform(0.0, s.registration_scale),
                 offset_v = rng.uniform(0.0, s.registration_scale);
    const std::vector<bool> cols = axis_holes(W, s.registration_scale, offset_u),
                            rows = axis_holes(H, s.registration_scale, offset_v);
    for (int v = 0; v < H; ++v)
      for (int u = 0; u < W; ++u)
        if (rows[static_cast<std::size_t>(v)] || cols[static_cast<std::size_t>(u)])
          out.at(v, u) = nan;
  }

  if (s.patches > 0) {
    // Object pixels: nearer than the frame's median (the table, where the camera looks at a
    // table) by more than 1 cm.
    std::vector<float> valid;
    for (const float z : clean.depth.depth_m)
      if (DepthImage::valid(z)) valid.push_back(z);
    float median = 0.0f;
    if (!valid.empty()) {
      auto mid = valid.begin() + static_cast<std::ptrdiff_t>(valid.size() / 2);
      std::nth_element(valid.begin(), mid, valid.end());
      median = *mid;
    }
    std::vector<int> object_px;
    for (int i = 0; i < W * H; ++i) {
      const float z = clean.depth.depth_m[static_cast<std::size_t>(i)];
      if (DepthImage::valid(z) && z < median - 0.01f) object_px.push_back(i);
    }
    for (int p = 0; p < s.patches; ++p) {
      const bool on_object = rng.chance(o.patch_on_object_share) && !object_px.empty();
      int cu = rng.uniform_int(0, W - 1), cv = rng.uniform_int(0, H - 1);
      const int pick =
          object_px.empty() ? 0 : rng.uniform_int(0, static_cast<int>(object_px.size()) - 1);
      if (on_object) {
        cu = object_px[static_cast<std::size_t>(pick)] % W;
        cv = object_px[static_cast<std::size_t>(pick)] / W;
      }
      const double area =
          std::exp(rng.uniform(std::log(o.patch_area_min_px), std::log(o.patch_area_max_px)));
      const double ratio = rng.uniform(1.0, 4.0), angle = rng.uniform(0.0, M_PI);
      const double a = std::sqrt(area * ratio / M_PI), b = a / ratio;
      const double ca = std::cos(angle), sa = std::sin(angle);
      const int r = static_cast<int>(std::ceil(a));
      for (int v = std::max(0, cv - r); v <= std::min(H - 1, cv + r); ++v) {
        for (int u = std::max(0, cu - r); u <= std::min(W - 1, cu + r); ++u) {
          const double x = (u - cu) * ca + (v - cv) * sa, y = -(u - cu) * sa + (v - cv) * ca;
          if ((x * x) / (a * a) + (y * y) / (b * b) <= 1.0) out.at(v, u) = nan;
        }
      }
    }
  }
  return out;
}

}  // namespace ggtwin::sim::datagen
