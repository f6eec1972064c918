// The simulated SR300's imperfections, applied to a clean rendered depth image
// (render_depth.h). On by default; each can be switched off or tuned from parameters.
//
// Model (in this order, on the clean depth z along the optical axis):
//  1. Invalid (NaN): nothing hit; z < min_range_m (paper Sec. V-A1: nothing closer than
//     150 mm) or z > max_range_m; black/reflective surfaces (no_depth_return): all
//     their pixels where the fraction is 1, else that fraction of them, dropped in
//     square cells of no_return_cell_px pixels (dark surfaces lose depth in patches)
//     drawn afresh each frame from a hash of (seed, frame index, cell);
//     depth discontinuities: a pixel whose 4-neighbour differs by more than
//     edge_threshold_m (or is empty), dilated to edge_width_px on each side; the
//     projector's shadow: with the emitter at x = emitter_baseline_m in the camera frame
//     (rectified, baseline along the image rows), a pixel is shadowed when another
//     surface on its row lies on the emitter's ray to it, i.e. the emitter column
//     u_e = u - fx * b / z is not monotonic along the row (scanned away from the emitter).
//  2. Noise: z += sigma(z) n with sigma(z) = noise_sigma_base_m +
//     noise_sigma_quadratic_per_m2 * z^2 (triangulation error grows with z^2), n of unit
//     variance and zero mean, approximately Gaussian (Irwin-Hall sum of four uniforms,
//     bounded at +-3.46 sigma), independent per pixel, from a counter-based hash of
//     (seed, frame index, pixel): the same seed and frame index give the same frame.
//  3. Quantisation to depth_unit_m (round to nearest; 0 disables).
// Frame drops (drop_probability, from the same hash) and latency_s are applied by the
// camera plugin. The defaults are assumptions where no source was fetched: the noise
// magnitudes, the 1/8 mm depth unit (commonly quoted, not confirmed), the 20 mm emitter
// baseline and its side (+x), the 1.5 m maximum range.
#pragma once

#include <cstdint>

#include "ggtwin/camera_intrinsics.h"
#include "ggtwin/depth_image.h"
#include "ggtwin/params.h"
#include "ggtwin/sim/render_depth.h"

namespace ggtwin::sim {

struct Sr300Options {
  double min_range_m = 0.15;
  double max_range_m = 1.5;
  bool noise = true;
  double noise_sigma_base_m = 0.0005;
  double noise_sigma_quadratic_per_m2 = 0.002;  // sigma(0.4 m) = 0.82 mm, sigma(1 m) = 2.5 mm
  double depth_unit_m = 0.000125;               // 0: no quantisation
  bool edge_invalidation = true;
  double edge_threshold_m = 0.005;
  int edge_width_px = 1;
  int no_return_cell_px = 4;  // patch size of a partial no-return surface's dropouts
  bool projector_shadow = true;
  double emitter_baseline_m = 0.02;  // signed: emitter at +x (right) of the depth camera
  double drop_probability = 0.0;     // fault tests: frames lost
  double latency_s = 0.0;            // fault tests: delay before a frame is available
  int threads = 2;                   // rows split over this many threads (1: one core per camera)
  bool avx512 = true;  // the per-pixel pass in AVX-512 where the CPU has it (the same bits)

  // No noise, quantisation, edge or shadow invalidation, drops or latency; the range
  // limits and no-return surfaces stay (they are what the camera measures at all).
  static Sr300Options ideal();
  // Reads: imperfections (bool, default true: false = ideal()), min_range_m,
  // max_range_m, noise, noise_sigma_base_m, noise_sigma_quadratic_per_m2, depth_unit_m,
  // edge_invalidation, edge_threshold_m, edge_width_px, no_return_cell_px, projector_shadow,
  // emitter_baseline_m, drop_probability, latency_s, model_threads. Bad values ->
  // ConfigError.
  static Sr300Options from_params(const Params& params);
};

// The frame the camera delivers for `clean` (NaN = invalid).
DepthImage apply_sr300_model(const RenderedDepth& clean, const CameraIntrinsics& intrinsics,
                             const Sr300Options& options, std::uint64_t seed,
                             std::uint64_t frame_index);

// Whether frame `frame_index` is lost (drop_probability), deterministic in the seed.
bool sr300_frame_dropped(const Sr300Options& options, std::uint64_t seed,
                         std::uint64_t frame_index);

}  // namespace ggtwin::sim
