#include "ggtwin/sim/datagen/dataset_generator.h"

#include <chrono>
#include <cstdio>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>

#include "ggtwin/atomic_file.h"
#include "ggtwin/dataset/ggtwin_format.h"
#include "ggtwin/error.h"
#include "ggtwin/gripper_geometry.h"
#include "ggtwin/gripper_spec.h"
#include "ggtwin/ordered_jobs.h"
#include "ggtwin/sim/finger_shape.h"
#include "ggtwin/sim/finger_side.h"
#include "ggtwin/sim/grasp_collision.h"
#include "ggtwin/sim/hand_mount.h"
#include "ggtwin/sim/object_manifest.h"

namespace ggtwin::sim::datagen {
namespace {

using nlohmann::json;

bool is_manifest_path(const std::string& token) {
  return token.find('/') != std::string::npos ||
         (token.size() > 5 && token.substr(token.size() - 5) == ".yaml");
}

// Fills the scene's object sources from the --objects tokens.
void resolve_objects(const std::vector<std::string>& tokens, SceneOptions& scene) {
  if (tokens.empty()) throw InputError("--objects: no object set given");
  scene.procedural = false;
  scene.manifest_objects.clear();
  bool none = false;
  for (const std::string& t : tokens) {
    if (t == "procedural") {
      scene.procedural = true;
    } else if (t == "none") {
      none = true;
    } else {
      std::filesystem::path file =
          is_manifest_path(t) ? std::filesystem::path(t) : default_objects_dir() / (t + ".yaml");
      if (!std::filesystem::is_regular_file(file))
        throw InputError("--objects: unknown object set '" + t + "' (no " + file.string() + ")");
      const ObjectManifest m = load_object_manifest(file);
      scene.manifest_objects.insert(scene.manifest_objects.end(), m.objects.begin(),
                                    m.objects.end());
    }
  }
  if (none && tokens.size() > 1) throw InputError("--objects: 'none' (bare table) stands alone");
  if (none) scene.kind = SceneKind::bare;
}

std::string resolve_renderer(const std::string& name) {
  if (name != "auto" && name != "egl" && name != "raycast")
    throw InputError("--renderer: unknown backend '" + name + "' (auto, egl or raycast)");
  if (name != "auto") return name;
  try {
    DepthRendererOptions o;
    o.backend = "egl";
    (void)make_depth_renderer(o);
    return "egl";
  } catch (const InputError&) {
    return "raycast";
  }
}

// What decides the images' content: a dataset resumes only with the same settings.
json settings_json(const DatagenOptions& o, const ImageOptions& io) {
  json j{{"objects", o.objects},
         {"scene", o.scene},
         {"renderer", io.renderer},
         {"image_size_px", {io.image_width_px, io.image_height_px}},
         {"crop_px", io.crop_px},
         {"grasps_per_image", io.candidates.count},
         {"grasp_depth_m", io.candidates.grasp_depth_m},
         {"max_opening_m", io.candidates.max_opening_m},
         {"force_limit_n", io.trial.force_limit_n},
         {"lift_m", io.trial.lift_m},
         {"camera_height_m", {io.scene.camera_height_min_m, io.scene.camera_height_max_m}},
         {"camera_max_tilt_deg", io.scene.camera_max_tilt_rad * 180.0 / M_PI},
         {"imperfections", io.camera.noise},
         {"sensor_randomisation", io.sensor.enabled ? json(io.sensor.classes) : json(false)},
         {"distractors", io.scene.distractors.enabled}};
  if (io.candidates.from_spec)  // a hand other than the default KG-2's
    j["hand"] = {
        {"spec", o.gripper_spec.filename().string() == "gripper.yaml"
                     ? o.gripper_spec.parent_path().filename().string()
                     : o.gripper_spec.string()},
        {"finger_joints", {io.hand_links.left_finger_joint, io.hand_links.right_finger_joint}},
        {"pads", {io.hand_links.left_pad_link, io.hand_links.right_pad_link}},
        {"pad_width_m", io.candidates.jaw_m},
        {"pad_below_tool_m", io.candidates.pad_below_tool_m},
        {"pad_friction", io.trial.finger_friction}};
  return j;
}

struct Totals {
  std::size_t grasps = 0, positives = 0, collisions = 0;
};

// `shard`: null for a whole dataset, else {index, count, begin, end}.
std::string manifest_meta(std::uint64_t seed, const json& settings, const Totals& t,
                          const json& shard = nullptr) {
  json meta{
      {"generator", "ggtwin datagen"},
      {"seed", seed},
      {"settings", settings},
      {"totals",
       {{"grasps", t.grasps}, {"positives", t.positives}, {"collision_negatives", t.collisions}}}};
  if (!shard.is_null()) meta["shard"] = shard;
  return meta.dump();
}

// Images already complete at `dir` (0 for none), refusing another dataset's folder.
std::size_t existing_count(const std::filesystem::path& dir, std::uint64_t seed,
                           const json& settings, const json& shard, Totals& totals) {
  if (!std::filesystem::exists(dir / "dataset.json")) return 0;
  const dataset::GgtwinManifest m = dataset::read_ggtwin_manifest(dir);
  const json meta = json::parse(m.meta_json);
  if (!meta.contains("seed") || meta["seed"] != seed || !meta.contains("settings") ||
      meta["settings"] != settings || meta.value("shard", json()) != shard) {
    throw InputError(dir.string() +
                     " holds a dataset made with another seed or other settings; use another --out "
                     "(or the same options to resume it)");
  }
  if (meta.contains("totals")) {
    const json& t = meta["totals"];
    totals.grasps = t.value("grasps", std::size_t{0});
    totals.positives = t.value("positives", std::size_t{0});
    totals.collisions = t.value("collision_negatives", std::size_t{0});
  }
  return m.count;
}

ImageOptions resolve_image_options(const DatagenOptions& options) {
  ImageOptions io = options.image;
  io.scene.kind = parse_scene_kind(options.scene);
  if (io.scene.kind == SceneKind::bare)
    throw InputError("--scene: use --objects none for a bare table");
  resolve_objects(options.objects, io.scene);
  io.renderer = resolve_renderer(options.renderer);
  return io;
}

}  // namespace

ImageOptions fitted_to_hand(ImageOptions io, const RobotModel& robot) {
  const GripperLinks& links = io.hand_links;
  const int left = robot.joint_index(links.left_finger_joint);
  double mechanical_m = 0.0;
  if (io.candidates.from_spec) {
    // The spec gave the pads; the fingers' travel comes from the kinematics.
    const FingerSide l(robot, links.left_finger_joint, links.left_pad_link, links.tool_link);
    const FingerSide r(robot, links.right_finger_joint, links.right_pad_link, links.tool_link);
    mechanical_m = 2.0 * std::min(l.max_half_opening(), r.max_half_opening());
  } else {
    const int right = robot.joint_index(links.right_finger_joint);
    const auto shape = finger_shape_from_urdf(robot, left, kKg2Geometry);
    if (!shape)
      throw InputError("--robot: " + robot.name() + "'s joint '" + links.left_finger_joint +
                       "' is not a prismatic finger with one collision box (--gripper takes a "
                       "gripper spec for other hands)");
    io.candidates.jaw_m = shape->finger_width_m;
    io.candidates.pad_below_tool_m = shape->tip_below_tool_m;
    mechanical_m = robot.joints()[static_cast<std::size_t>(left)].upper +
                   robot.joints()[static_cast<std::size_t>(right)].upper;
  }
  if (io.candidates.max_opening_m > mechanical_m + 1e-9) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "--max-opening-m: %g m is wider than %s's fingers open (%g m)",
                  io.candidates.max_opening_m, robot.name().c_str(), mechanical_m);
    throw InputError(buf);
  }
  return io;
}

RobotModel load_robot(const DatagenOptions& options) {
  if (!options.gripper_spec.empty()) {
    if (!options.robot_urdf.empty())
      throw InputError("--gripper: give --robot or --gripper, not both");
    const GripperSpec spec = load_gripper_spec(options.gripper_spec);
    const auto arm = default_objects_dir().parent_path() / "robots" / "mico.urdf";
    return RobotModel::from_urdf_string(mount_hand_urdf(arm, spec.urdf, "mico_flange"),
                                        arm.string() + " + " + spec.urdf.string(),
                                        arm.parent_path());
  }
  const std::filesystem::path urdf =
      options.robot_urdf.empty() ? default_robot_urdf() : options.robot_urdf;
  if (!std::filesystem::is_regular_file(urdf))
    throw InputError("--robot: no URDF at " + urdf.string());
  return RobotModel::from_urdf_file(urdf);
}

ImageOptions with_gripper_spec(ImageOptions io, const DatagenOptions& options, bool opening_given,
                               bool force_given) {
  if (options.gripper_spec.empty()) return io;
  const GripperSpec spec = load_gripper_spec(options.gripper_spec);
  io.hand_links.tool_link = spec.tool_link;
  io.hand_links.left_finger_joint = spec.finger_joints[0];
  io.hand_links.right_finger_joint = spec.finger_joints[1];
  io.hand_links.left_pad_link = spec.pad_links[0];
  io.hand_links.right_pad_link = spec.pad_links[1];
  io.hand_links.palm_root_link = hand_root_link(spec.urdf);
  io.candidates.from_spec = true;
  io.candidates.jaw_m = spec.pad.finger_width_m;
  io.candidates.pad_below_tool_m = spec.pad.tip_below_tool_m;
  if (!opening_given) io.candidates.max_opening_m = spec.datasheet.stroke_m;
  if (!force_given) io.trial.force_limit_n = spec.grip_force_n;
  io.trial.finger_friction = spec.datasheet.pad_friction;
  return io;
}

std::vector<DepthImage> render_dataset_frames(const DatagenOptions& options, std::size_t count,
                                              const std::function<void(std::size_t)>& on_frame) {
  const RobotModel robot = load_robot(options);
  const ImageOptions io = fitted_to_hand(resolve_image_options(options), robot);
  ImageGenerator gen(io, robot);
  std::vector<DepthImage> frames;
  frames.reserve(count);
  for (std::size_t i = 0; i < count; ++i) {
    Rng rng(image_seed(options.seed, i));
    frames.push_back(std::move(gen.render_frame(rng).depth));
    if (on_frame) on_frame(i + 1);
  }
  return frames;
}

DatagenSummary generate_dataset(const DatagenOptions& options,
                                const std::function<void(const DatagenProgress&)>& on_image) {
  if (options.out_dir.empty()) throw InputError("--out: no output folder given");
  if (std::filesystem::exists(options.out_dir) && !std::filesystem::is_directory(options.out_dir))
    throw InputError("--out: " + options.out_dir.string() + " exists and is not a folder");
  if (options.images < 1 || options.images > 1000000)
    throw InputError("--images: must be in [1, 1000000]");
  if (options.threads < 1 || options.threads > 256)
    throw InputError("--threads: must be in [1, 256]");
  if (options.image.candidates.count < 1 || options.image.candidates.count > 1000)
    throw InputError("--grasps-per-image: must be in [1, 1000]");

  const RobotModel robot = load_robot(options);
  const ImageOptions io = fitted_to_hand(resolve_image_options(options), robot);

  const json settings = settings_json(options, io);
  const bool sharded = options.shard_count > 0;
  if (sharded && (options.shard_index < 1 || options.shard_index > options.shard_count))
    throw InputError("--shard: must be I/N with 1 <= I <= N");
  const auto n = static_cast<std::size_t>(std::max(1, options.shard_count));
  const auto k = static_cast<std::size_t>(std::max(1, options.shard_index));
  const std::size_t begin = sharded ? options.images * (k - 1) / n : 0;
  const std::size_t end = sharded ? options.images * k / n : options.images;
  const json shard =
      sharded ? json{{"index", k}, {"count", n}, {"begin", begin}, {"end", end}} : json(nullptr);
  Totals totals;
  const std::size_t start =
      begin +
      std::min(existing_count(options.out_dir, options.seed, settings, shard, totals), end - begin);
  DatagenSummary summary;
  summary.renderer = io.renderer;
  DatagenProgress& p = summary.progress;
  p.total = end - begin;
  p.done = p.resumed_from = start - begin;
  if (start >= end) {
    // A shard of no images (more shards than images) is still a complete shard.
    if (sharded && !std::filesystem::exists(options.out_dir / "dataset.json")) {
      std::filesystem::create_directories(options.out_dir);
      dataset::write_ggtwin_manifest(options.out_dir, 0,
                                     manifest_meta(options.seed, settings, totals, shard));
    }
    return summary;
  }
  std::filesystem::create_directories(options.out_dir);

  const int thread_count = static_cast<int>(
      std::min<std::size_t>(static_cast<std::size_t>(options.threads), end - start));
  const auto t0 = std::chrono::steady_clock::now();
  // Images are written in index order, each followed by the manifest that counts it, so a
  // run stopped at any point leaves a dataset of whole images only.
  run_jobs_in_order<GeneratedImage>(
      end - start, thread_count,
      [&] {
        return [&, gen = std::make_shared<ImageGenerator>(io, robot)](std::size_t job) {
          return gen->generate(options.seed, start + job);
        };
      },
      [&](std::size_t job, GeneratedImage&& img) {
        const std::size_t i = start + job;
        dataset::write_ggtwin_image(options.out_dir, i, img.image);
        totals.grasps += static_cast<std::size_t>(img.stats.grasps);
        totals.positives += static_cast<std::size_t>(img.stats.positives);
        totals.collisions += static_cast<std::size_t>(img.stats.collisions);
        dataset::write_ggtwin_manifest(options.out_dir, i + 1 - begin,
                                       manifest_meta(options.seed, settings, totals, shard));
        p.done = i + 1 - begin;
        p.grasps += static_cast<std::size_t>(img.stats.grasps);
        p.positives += static_cast<std::size_t>(img.stats.positives);
        p.collisions += static_cast<std::size_t>(img.stats.collisions);
        p.elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        if (on_image) on_image(p);
      });
  return summary;
}

std::size_t merge_dataset_shards(const std::filesystem::path& out,
                                 const std::vector<std::filesystem::path>& dirs) {
  if (dirs.empty()) throw InputError("merge: no shard folders given");
  if (std::filesystem::exists(out) && !std::filesystem::is_empty(out))
    throw InputError(out.string() + " is not empty: merge writes a new dataset folder");
  json first;
  std::map<std::size_t, std::filesystem::path> by_index;
  std::size_t count = 0, images = 0;
  Totals totals;
  struct Range {
    std::filesystem::path dir;
    std::size_t begin, end;
  };
  std::vector<Range> ranges;
  for (const auto& dir : dirs) {
    const dataset::GgtwinManifest m = dataset::read_ggtwin_manifest(dir);
    const json meta = json::parse(m.meta_json);
    if (!meta.contains("shard"))
      throw InputError(dir.string() + " is not a dataset shard (made without --shard I/N)");
    const json& sh = meta["shard"];
    const std::string name =
        std::to_string(sh.value("index", 0)) + "/" + std::to_string(sh.value("count", 0));
    json common = meta;
    common.erase("shard");
    common.erase("totals");
    if (first.is_null()) {
      first = common;
      count = sh.value("count", std::size_t{0});
    } else if (common != first || sh.value("count", std::size_t{0}) != count) {
      throw InputError(dir.string() + " (shard " + name + ") is a shard of another dataset than " +
                       dirs.front().string());
    }
    const auto index = sh.value("index", std::size_t{0});
    if (!by_index.emplace(index, dir).second)
      throw InputError("shard " + name + " is given twice (" + by_index[index].string() + ", " +
                       dir.string() + ")");
    const auto b = sh.value("begin", std::size_t{0}), e = sh.value("end", std::size_t{0});
    if (m.count != e - b)
      throw InputError("shard " + name + " (" + dir.string() + ") is incomplete: " +
                       std::to_string(m.count) + " of " + std::to_string(e - b) +
                       " images; resume it with the same ggtwin datagen ... --shard " + name);
    const json& t = meta.value("totals", json::object());
    totals.grasps += t.value("grasps", std::size_t{0});
    totals.positives += t.value("positives", std::size_t{0});
    totals.collisions += t.value("collision_negatives", std::size_t{0});
    images = std::max(images, e);
    ranges.push_back({dir, b, e});
  }
  for (std::size_t i = 1; i <= count; ++i)
    if (!by_index.count(i))
      throw InputError("shard " + std::to_string(i) + "/" + std::to_string(count) + " is missing");
  for (const Range& r : ranges)
    for (std::size_t i = r.begin; i < r.end; ++i) {
      copy_file_atomically(dataset::ggtwin_depth_path(r.dir, i),
                           dataset::ggtwin_depth_path(out, i));
      copy_file_atomically(dataset::ggtwin_grasps_path(r.dir, i),
                           dataset::ggtwin_grasps_path(out, i));
    }
  dataset::write_ggtwin_manifest(
      out, images, manifest_meta(first["seed"].get<std::uint64_t>(), first["settings"], totals));
  return images;
}

}  // namespace ggtwin::sim::datagen
