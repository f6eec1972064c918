// What real wrist and fixed depth cameras deliver that one simulated SR300 does not,
// drawn afresh for every generated image so a model trained on the twin's frames has seen
// it (`ggtwin datagen`; each part on by default, its range documented beside it). The
// figures to match come from real frames, measured the same way for both
// (`ggtwin datagen --sensor-stats`).
//
// Per image, from the image's own generator (deterministic in seed and index):
//  - a camera class (its 640x480 intrinsics, depth unit, range, noise, emitter side;
//    for active stereo the band at the left edge that only one imager sees);
//  - a range cut-off nearer than the class's (drivers and datasets clip far depth);
//  - a depth image registered to a colour camera: the depth camera's coarser pixel
//    grid forward-mapped onto the colour grid leaves whole rows and columns without a
//    sample (the regular hole lattice of a registered F200 frame);
//  - hole patches: ellipses of no return, most on objects (dark and specular parts);
//  - flying pixels: edge pixels that read a mix of the two surfaces instead of nothing.
// The stored crop stays the detector's crop_px pixels, as it is cut at run time from any
// camera, so an object's size in the crop follows each class's focal length.
#pragma once

#include <string>
#include <vector>

#include "ggtwin/camera_intrinsics.h"
#include "ggtwin/depth_image.h"
#include "ggtwin/sim/datagen/datagen_random.h"
#include "ggtwin/sim/render_depth.h"
#include "ggtwin/sim/sr300_model.h"

namespace ggtwin::sim::datagen {

struct CameraClass {
  std::string name;
  CameraIntrinsics
      intrinsics;  // 640 x 480 (the depth stream, or the colour grid it is registered to)
  double depth_unit_m = 0.001;
  double min_range_m = 0.2, max_range_m = 1.5;
  double noise_sigma_base_m = 0.0005, noise_sigma_quadratic_per_m2 = 0.002;
  double emitter_baseline_m = 0.02;  // the projector (or second imager) offset along +x
  double registration_scale = 0.0;   // colour / depth focal ratio when always registered
  bool stereo_left_band = false;     // active stereo: no depth where one imager sees alone
};

// sr300, d435, primesense, f200 (sensor_randomisation.cc gives each figure's source).
const std::vector<CameraClass>& camera_classes();
const CameraClass& camera_class(const std::string& name);  // InputError for an unknown name

struct SensorRandomisationOptions {
  bool enabled = true;  // false: the plain SR300 model, as the simulated camera plugin uses
  std::vector<std::string> classes = {"sr300", "d435", "primesense", "f200"};  // drawn uniformly
  // Only classes whose minimum range lies this far before the table at the image centre
  // are drawn: a camera set up that close sees nothing.
  double min_range_room_m = 0.12;
  // Range cut-off: with this probability the far limit is drawn in [min, max] times the
  // depth of the table at the image centre (what is aimed at stays in range).
  double cutoff_probability = 0.5;
  double cutoff_min_ratio = 1.05, cutoff_max_ratio = 1.6;
  // Registered to colour: with this probability (f200: always) at a colour/depth focal
  // ratio drawn in [min, max].
  double registration_probability = 0.35;
  double registration_scale_min = 1.15, registration_scale_max = 1.35;
  // Hole patches: up to max_patches per frame, areas log-uniform in [min, max] px, axis
  // ratio up to 4, centred on an object (a pixel nearer than the table) with on_object_share.
  int max_patches = 10;
  double patch_area_min_px = 30.0, patch_area_max_px = 10000.0;
  double patch_on_object_share = 0.7;
  // Flying pixels: a fraction drawn in [0, max] of the edge pixels the model invalidated
  // read a depth between the surfaces either side instead.
  double flying_max_fraction = 0.5;
};

// The camera drawn for one image: its intrinsics and SR300-model options, and the extra
// artefacts' draws.
struct DrawnSensor {
  std::string class_name = "sr300";
  CameraIntrinsics intrinsics;
  Sr300Options camera;
  double registration_scale = 0.0;  // 0: not registered
  bool stereo_left_band = false;
  int patches = 0;
  double flying_fraction = 0.0;
  std::uint64_t artefact_seed = 0;
};

// Draws the image's camera from `rng` (`base`: the SR300 options otherwise used) for a
// view whose image centre sees the table at `aim_depth_m`. With options.enabled false:
// the SR300 with `base`, nothing drawn from rng.
DrawnSensor draw_sensor(const SensorRandomisationOptions& options, const Sr300Options& base,
                        int width_px, int height_px, double aim_depth_m, Rng& rng);

// The frame the drawn camera delivers for `clean`: the SR300 model with the class's
// options, then registration holes, hole patches and flying pixels.
DepthImage apply_drawn_sensor(const RenderedDepth& clean, const DrawnSensor& sensor,
                              const SensorRandomisationOptions& options, std::uint64_t seed);

// The registered lattice alone (tests): the pixels of a width x height colour grid that
// no depth pixel lands on when the depth grid is `scale` times coarser.
std::vector<bool> registration_holes(int width_px, int height_px, double scale);

}  // namespace ggtwin::sim::datagen
