#include "ggtwin/sim/object_manifest.h"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include "ggtwin/error.h"
#include "ggtwin/transforms.h"

#ifndef GGTWIN_SOURCE_OBJECTS_DIR
#define GGTWIN_SOURCE_OBJECTS_DIR ""
#endif
#ifndef GGTWIN_INSTALL_OBJECTS_DIR
#define GGTWIN_INSTALL_OBJECTS_DIR ""
#endif

namespace ggtwin::sim {
namespace {

double checked_positive(const Params& p, const std::string& key, double v) {
  if (!(v > 0.0) || !std::isfinite(v)) p.fail(key, key + " must be a positive number");
  return v;
}
double positive(const Params& p, const std::string& key) {
  return checked_positive(p, key, p.get_double(key));
}
double positive(const Params& p, const std::string& key, double fallback) {
  return checked_positive(p, key, p.get_double(key, fallback));
}

// A list of [x, y, z] points under `key`.
std::vector<Eigen::Vector3d> points_of(const Params& p, const std::string& key,
                                       std::size_t min_count) {
  const ParamNodePtr n = p.node()->find(key);
  if (!n) p.fail(key, "missing required key '" + key + "'");
  n->used = true;
  if (n->kind != ParamNode::Kind::list) n->fail("expected a list of [x, y, z] points");
  std::vector<Eigen::Vector3d> out;
  for (const auto& item : n->items) {
    const std::vector<double> v = item->as_doubles();
    if (v.size() != 3)
      item->fail("expected [x, y, z], found " + std::to_string(v.size()) + " numbers");
    out.emplace_back(v[0], v[1], v[2]);
  }
  if (out.size() < min_count) n->fail("expected at least " + std::to_string(min_count) + " points");
  return out;
}

ShapePart hull_part(std::vector<Eigen::Vector3d> points, const Eigen::Isometry3d& T) {
  ShapePart s;
  s.kind = ShapePart::Kind::hull;
  s.points_m = std::move(points);
  s.T_object_part = T;
  return s;
}

void add_ring(const Params& r, const Eigen::Isometry3d& T, std::vector<ShapePart>& out) {
  const double ri = r.get_double("inner_radius_m");
  const double ro = positive(r, "outer_radius_m");
  const double h = positive(r, "height_m");
  const double arc = r.get_double("arc_rad", 2.0 * M_PI);
  const std::int64_t segments = r.get_int("segments", 12);
  if (!(ri >= 0.0 && ri < ro))
    r.fail("inner_radius_m", "need 0 <= inner_radius_m < outer_radius_m");
  if (!(arc > 0.0 && arc <= 2.0 * M_PI + 1e-9)) r.fail("arc_rad", "arc_rad must be in (0, 2 pi]");
  if (segments < 1 || segments > 256) r.fail("segments", "segments must be in [1, 256]");
  const double da = arc / static_cast<double>(segments);
  for (std::int64_t k = 0; k < segments; ++k) {
    std::vector<Eigen::Vector3d> pts;
    for (double a : {da * static_cast<double>(k), da * (static_cast<double>(k) + 0.5),
                     da * static_cast<double>(k + 1)}) {
      for (double z : {-0.5 * h, 0.5 * h}) {
        pts.emplace_back(ro * std::cos(a), ro * std::sin(a), z);
        pts.emplace_back(ri * std::cos(a), ri * std::sin(a), z);
      }
    }
    out.push_back(hull_part(std::move(pts), T));
  }
}

void add_chain(const Params& c, const Eigen::Isometry3d& T, std::vector<ShapePart>& out) {
  const std::vector<Eigen::Vector3d> pts = points_of(c, "points_m", 2);
  const double radius = positive(c, "radius_m");
  for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
    const Eigen::Vector3d d = pts[i + 1] - pts[i];
    if (d.norm() < 1e-9) c.fail("points_m", "two consecutive chain points coincide");
    ShapePart s;
    s.kind = ShapePart::Kind::capsule;
    s.radius_m = radius;
    s.height_m = d.norm();
    Eigen::Isometry3d Ts = Eigen::Isometry3d::Identity();
    Ts.linear() =
        Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), d).toRotationMatrix();
    Ts.translation() = 0.5 * (pts[i] + pts[i + 1]);
    s.T_object_part = T * Ts;
    out.push_back(s);
  }
}

void add_shape_part(const Params& p, std::vector<ShapePart>& out);

// no_depth_return: true (no pixel of the surface returns depth), false (all do), or
// the fraction in [0, 1] of its pixels that return none.
std::optional<double> read_no_return(const Params& p) {
  const ParamNodePtr n = p.node()->find("no_depth_return");
  if (!n) return std::nullopt;
  const auto numeric = [](char c) {
    return std::isdigit(static_cast<unsigned char>(c)) != 0 || c == '.' || c == '-' || c == '+';
  };
  if (n->kind == ParamNode::Kind::scalar && !n->scalar.empty() && numeric(n->scalar.front())) {
    const double f = n->as_double();
    if (!(f >= 0.0 && f <= 1.0))
      n->fail("no_depth_return must be true, false or a fraction in [0, 1]");
    return f;
  }
  return n->as_bool() ? 1.0 : 0.0;
}

// One manifest part (which may expand into several convex parts: rings, chains), with
// its optional no_depth_return override applied to each.
void add_part(const Params& p, std::vector<ShapePart>& out) {
  const std::size_t first = out.size();
  const std::optional<double> no_return = read_no_return(p);
  add_shape_part(p, out);
  for (std::size_t i = first; i < out.size(); ++i) out[i].no_return_fraction = no_return;
}

void add_shape_part(const Params& p, std::vector<ShapePart>& out) {
  static const std::vector<std::string> kinds = {
      "box", "sphere", "cylinder", "capsule", "hull", "ellipsoid", "ring", "chain", "mesh"};
  std::string kind;
  for (const auto& k : kinds) {
    if (!p.has(k)) continue;
    if (!kind.empty()) p.fail(k, "a part has one shape; found both '" + kind + "' and '" + k + "'");
    kind = k;
  }
  if (kind.empty())
    p.fail("",
           "a part needs one shape key: box, sphere, cylinder, capsule, hull, ellipsoid, "
           "ring, chain or mesh");
  const Eigen::Vector3d xyz = p.get_vector_opt("xyz_m", 3).value_or(Eigen::Vector3d::Zero());
  const Eigen::Vector3d rpy = p.get_vector_opt("rpy_rad", 3).value_or(Eigen::Vector3d::Zero());
  const Eigen::Isometry3d T = pose_from_xyz_rpy(xyz, rpy);
  const Params s = p.child(kind);
  ShapePart part;
  part.T_object_part = T;
  if (kind == "box") {
    part.kind = ShapePart::Kind::box;
    part.size_m = s.get_vector("size_m", 3);
    if (!(part.size_m.minCoeff() > 0.0)) s.fail("size_m", "box sizes must be positive");
  } else if (kind == "sphere") {
    part.kind = ShapePart::Kind::sphere;
    part.radius_m = positive(s, "radius_m");
  } else if (kind == "cylinder" || kind == "capsule") {
    part.kind = kind == "cylinder" ? ShapePart::Kind::cylinder : ShapePart::Kind::capsule;
    part.radius_m = positive(s, "radius_m");
    part.height_m = positive(s, "height_m");
  } else if (kind == "hull") {
    part = hull_part(points_of(s, "points_m", 4), T);
  } else if (kind == "ellipsoid") {
    const Eigen::Vector3d r = s.get_vector("radii_m", 3);
    if (!(r.minCoeff() > 0.0)) s.fail("radii_m", "ellipsoid radii must be positive");
    std::vector<Eigen::Vector3d> pts;
    constexpr int kLat = 7, kLon = 12;
    for (int i = 0; i <= kLat; ++i) {
      const double th = M_PI * i / kLat;
      for (int j = 0; j < (i == 0 || i == kLat ? 1 : kLon); ++j) {
        const double ph = 2.0 * M_PI * j / kLon;
        pts.emplace_back(r.x() * std::sin(th) * std::cos(ph), r.y() * std::sin(th) * std::sin(ph),
                         r.z() * std::cos(th));
      }
    }
    part = hull_part(std::move(pts), T);
  } else if (kind == "ring") {
    add_ring(s, T, out);
    s.require_all_used();
    return;
  } else if (kind == "chain") {
    add_chain(s, T, out);
    s.require_all_used();
    return;
  } else {  // mesh
    part.kind = ShapePart::Kind::mesh;
    part.mesh_file = s.get_path("file");
    std::string ext = part.mesh_file.extension().string();
    for (auto& ch : ext) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    if (ext != ".obj" && ext != ".stl")
      s.fail("file", "mesh file must be .obj or .stl: " + part.mesh_file.string());
    if (!std::filesystem::exists(part.mesh_file))
      s.fail("file", "mesh file not found: " + part.mesh_file.string());
    part.decomposition = s.get_string("decomposition", "hull");
    if (part.decomposition != "hull" && part.decomposition != "given" &&
        part.decomposition != "hacd")
      s.fail("decomposition",
             "decomposition must be 'hull', 'given' or 'hacd', found '" + part.decomposition + "'");
    if (part.decomposition == "hacd") {
      // 16 hulls are enough for the grasping-scale objects here (Dex-Net's adversarial
      // parts need ~5-12) and keep contact generation cheap; 1 cm of concavity is about
      // a gripper finger's thickness: dents a finger cannot enter need not be modelled.
      const std::int64_t max_hulls = s.get_int("max_hulls", part.max_hulls);
      if (max_hulls < 1 || max_hulls > 256) s.fail("max_hulls", "max_hulls must be in [1, 256]");
      part.max_hulls = static_cast<int>(max_hulls);
      part.concavity_m = positive(s, "concavity_m", part.concavity_m);
    } else {
      for (const char* key : {"max_hulls", "concavity_m"})
        if (s.has(key)) s.fail(key, std::string(key) + " applies to decomposition 'hacd' only");
    }
  }
  out.push_back(part);
}

}  // namespace

ObjectSpec parse_object_spec(const Params& e, const std::string& set) {
  static const std::regex kSnake("[a-z][a-z0-9_]*");
  ObjectSpec o;
  o.set = set;
  o.source = e.mark().str();
  o.name = e.get_string("name");
  if (!std::regex_match(o.name, kSnake))
    e.fail("name", "object names are lower_snake_case, found '" + o.name + "'");
  o.mass_kg = positive(e, "mass_kg");
  o.friction = e.get_double("friction", o.friction);
  if (!(o.friction >= 0.0 && o.friction <= 5.0)) e.fail("friction", "friction must be in [0, 5]");
  o.rolling_friction = e.get_double("rolling_friction_m", o.rolling_friction);
  if (!(o.rolling_friction >= 0.0)) e.fail("rolling_friction_m", "must be >= 0");
  o.spinning_friction = e.get_double("spinning_friction_m", o.spinning_friction);
  if (!(o.spinning_friction >= 0.0)) e.fail("spinning_friction_m", "must be >= 0");
  o.restitution = e.get_double("restitution", o.restitution);
  if (!(o.restitution >= 0.0 && o.restitution <= 1.0))
    e.fail("restitution", "restitution must be in [0, 1]");
  o.scale = e.get_double("scale", 1.0);
  if (!(o.scale > 0.0)) e.fail("scale", "scale must be positive");
  o.no_return_fraction = read_no_return(e).value_or(0.0);
  const ParamNodePtr parts = e.node()->find("parts");
  if (!parts) e.fail("parts", "missing required key 'parts' (a list of shapes)");
  parts->used = true;
  if (parts->kind != ParamNode::Kind::list || parts->items.empty())
    parts->fail("parts must be a non-empty list of shapes");
  for (const auto& item : parts->items) add_part(Params(item, e.base_dir()), o.parts);
  e.require_all_used();
  return o;
}

ObjectManifest parse_object_manifest(const std::string& yaml_text, const std::string& label,
                                     const std::filesystem::path& base_dir) {
  const Params root = Params::from_yaml(yaml_text, label, base_dir);
  ObjectManifest m;
  m.file = label;
  m.set = root.get_string("set");
  (void)root.get_string("description", "");
  const ParamNodePtr list = root.node()->find("objects");
  if (!list) root.fail("objects", "missing required key 'objects' (a list)");
  list->used = true;
  if (list->kind != ParamNode::Kind::list || list->items.empty())
    list->fail("objects must be a non-empty list");
  std::set<std::string> names;
  for (const auto& item : list->items) {
    ObjectSpec o = parse_object_spec(Params(item, base_dir), m.set);
    if (!names.insert(o.name).second) item->fail("duplicate object name '" + o.name + "'");
    m.objects.push_back(std::move(o));
  }
  root.require_all_used();
  return m;
}

ObjectManifest load_object_manifest(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw InputError(file.string() + ": cannot open object manifest");
  std::ostringstream s;
  s << in.rdbuf();
  return parse_object_manifest(s.str(), file.string(), file.parent_path());
}

const ObjectSpec& ObjectManifest::get(const std::string& name) const {
  std::string all;
  for (const auto& o : objects) {
    if (o.name == name) return o;
    all += (all.empty() ? "" : ", ") + o.name;
  }
  throw InputError(file.string() + ": set '" + set + "' has no object '" + name + "' (it has " +
                   all + ")");
}

std::filesystem::path default_objects_dir() {
  if (const char* env = std::getenv("GGTWIN_OBJECTS_DIR"); env != nullptr && *env != '\0')
    return env;
  const std::filesystem::path source = GGTWIN_SOURCE_OBJECTS_DIR;
  if (!source.empty() && std::filesystem::is_directory(source)) return source;
  return GGTWIN_INSTALL_OBJECTS_DIR;
}

}  // namespace ggtwin::sim
