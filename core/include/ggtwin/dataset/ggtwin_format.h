// The twin's own grasp dataset on disk ("ggtwin-grasp-dataset", version 1): depth images
// in metres with labelled grasp rectangles, camera intrinsics and pose. Layout, field
// meanings and the angle convention: GGTWIN_DATASET_FORMAT.md beside this header.
#pragma once

#include <Eigen/Geometry>
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "ggtwin/camera_intrinsics.h"
#include "ggtwin/dataset/grasp_rectangle.h"
#include "ggtwin/depth_image.h"

namespace ggtwin::dataset {

inline constexpr const char* kGgtwinFormatName = "ggtwin-grasp-dataset";
inline constexpr int kGgtwinFormatVersion = 1;

struct LabelledGrasp {
  GraspRectangle rect;  // opening_px, jaw_px and angle as GraspRectangle documents
  bool success = false;
  std::string outcome;  // free text, e.g. "lifted", "slipped", "missed", "collision"
};

struct GgtwinImage {
  DepthImage depth_m;  // float32 metres, NaN invalid
  CameraIntrinsics intrinsics;
  Eigen::Isometry3d T_base_camera = Eigen::Isometry3d::Identity();
  std::vector<LabelledGrasp> grasps;
  std::string meta_json = "{}";  // any JSON value (text); kept verbatim in meaning
};

struct GgtwinManifest {
  std::size_t count = 0;         // images 0 .. count-1 are complete
  std::string meta_json = "{}";  // generator, seed, scenario, ...
};

// File names of image `index` under `dir` (6-digit zero-padded index).
std::filesystem::path ggtwin_depth_path(const std::filesystem::path& dir, std::size_t index);
std::filesystem::path ggtwin_grasps_path(const std::filesystem::path& dir, std::size_t index);

// Writes images/NNNNNN_depth.npy and images/NNNNNN_grasps.json, each atomically, creating
// the folders. Throws InputError for an empty image, non-finite grasp values or meta_json
// that is not JSON. An image counts only once a manifest that includes it is written.
void write_ggtwin_image(const std::filesystem::path& dir, std::size_t index,
                        const GgtwinImage& image);
// Writes dir/dataset.json atomically; meta_json must be a JSON object.
void write_ggtwin_manifest(const std::filesystem::path& dir, std::size_t count,
                           const std::string& meta_json = "{}");

// Throw InputError (one line naming the file) for a missing or malformed file, another
// format name, or an unsupported version.
GgtwinManifest read_ggtwin_manifest(const std::filesystem::path& dir);
GgtwinImage read_ggtwin_image(const std::filesystem::path& dir, std::size_t index);

}  // namespace ggtwin::dataset
