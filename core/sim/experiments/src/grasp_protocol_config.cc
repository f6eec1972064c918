#include "grasp_protocol_config.h"

#include <algorithm>
#include <cstring>

#include "ggtwin/error.h"
#include "ggtwin/fnv1a.h"
#include "ggtwin/scenario.h"
#include "ggtwin/seed_derivation.h"
#include "ggtwin/sim/object_manifest.h"

namespace ggtwin::sim {
namespace {

std::vector<std::string> names_of(const Params& p, const std::string& key) {
  std::vector<std::string> out;
  const ParamNodePtr n = p.node()->find(key);
  if (!n) return out;
  n->used = true;
  if (n->kind == ParamNode::Kind::scalar) return {n->as_string()};
  if (n->kind != ParamNode::Kind::list) n->fail(key + " must be a name or a list of names");
  for (const auto& item : n->items) {
    item->used = true;
    out.push_back(item->as_string());
  }
  return out;
}

}  // namespace

const char* protocol_name(GraspProtocolKind kind) {
  switch (kind) {
    case GraspProtocolKind::static_objects:
      return "static";
    case GraspProtocolKind::dynamic:
      return "dynamic";
    case GraspProtocolKind::clutter:
      return "clutter";
    case GraspProtocolKind::dynamic_clutter:
      return "dynamic_clutter";
    case GraspProtocolKind::kinematic_error:
      return "kinematic_error";
  }
  return "?";
}

GraspProtocolConfig read_grasp_protocol_config(GraspProtocolKind kind, const Params& p,
                                               const Scenario& scenario,
                                               const RunOptions& options) {
  GraspProtocolConfig c;
  c.kind = kind;
  c.moves = kind == GraspProtocolKind::dynamic || kind == GraspProtocolKind::dynamic_clutter;
  c.object_sets = names_of(p, "object_sets");
  if (c.object_sets.empty()) p.fail("object_sets", "name the object sets (e.g. [household])");
  const std::filesystem::path dir = p.get_path("objects_dir", default_objects_dir());
  std::vector<ObjectSpec> all;
  std::vector<std::string> all_sets;
  for (const auto& set : c.object_sets) {
    const auto file = dir / (set + ".yaml");
    if (!std::filesystem::exists(file))
      p.fail("object_sets", "no object set '" + set + "' (" + file.string() + ")");
    const ObjectManifest m = load_object_manifest(file);
    all.insert(all.end(), m.objects.begin(), m.objects.end());
    all_sets.insert(all_sets.end(), m.objects.size(), set);
  }
  std::vector<std::string> wanted = names_of(p, "objects");
  if (!options.objects.empty()) wanted = options.objects;
  if (wanted.empty()) {
    c.objects = all;
    c.object_set_of = all_sets;
  } else {
    for (const auto& name : wanted) {
      auto it =
          std::find_if(all.begin(), all.end(), [&](const ObjectSpec& o) { return o.name == name; });
      if (it == all.end()) {
        std::string known;
        for (const auto& o : all) known += (known.empty() ? "" : ", ") + o.name;
        throw InputError("no object '" + name + "' in the object sets of " +
                         scenario.file.string() + " (known: " + known + ")");
      }
      c.objects.push_back(*it);
      c.object_set_of.push_back(all_sets[static_cast<std::size_t>(it - all.begin())]);
    }
  }
  if (c.objects.empty()) p.fail("object_sets", "the object sets hold no objects");

  c.trials = p.get_int("trials", c.clutter() ? 10 : 10);
  if (options.trials) c.trials = *options.trials;
  if (c.trials <= 0) p.fail("trials", "trials must be positive");

  if (const ParamNodePtr n = p.node()->find("controllers")) {
    n->used = true;
    if (n->kind == ParamNode::Kind::list) {
      for (const auto& item : n->items) {
        item->used = true;
        c.controllers.push_back({item->as_string(), nullptr});
      }
    } else if (n->kind == ParamNode::Kind::map) {
      for (const auto& [name, sub] : n->entries) {
        if (sub->kind != ParamNode::Kind::map && sub->kind != ParamNode::Kind::null)
          sub->fail("controllers." + name + " must be a map of the controller's parameters");
        c.controllers.push_back({name, sub->kind == ParamNode::Kind::map ? sub : nullptr});
        sub->mark_used_recursive();  // checked by the plugin itself when configured
      }
    } else {
      n->fail("controllers must be a list of controller plugins or a map plugin -> parameters");
    }
  }
  if (c.controllers.empty()) {
    const RoleBinding* b = scenario.role(PluginKind::controller);
    if (b == nullptr)
      throw ConfigError(scenario.file.string() + ": the scenario names no controller");
    c.controllers.push_back({b->plugin, b->params.node()});
  }

  if (kind == GraspProtocolKind::kinematic_error) {
    c.sigmas =
        p.has("sigmas") ? p.get_doubles("sigmas") : std::vector<double>{0.0, 0.05, 0.1, 0.15};
    for (double s : c.sigmas)
      if (!(s >= 0.0 && s < 1.0)) p.fail("sigmas", "every sigma must be in [0, 1)");
    if (c.sigmas.empty()) p.fail("sigmas", "give at least one sigma");
    const std::string feedback = p.get_string("pose_feedback", "measured");
    if (feedback == "commanded")
      c.pose_feedback = PoseFeedback::commanded;
    else if (feedback != "measured")
      p.fail("pose_feedback", "must be 'measured' (the paper's experiment) or 'commanded'");
  }
  c.control_rate_hz = p.get_double("control_rate_hz", c.control_rate_hz);
  if (!(c.control_rate_hz > 0.0 && c.control_rate_hz <= 1000.0))
    p.fail("control_rate_hz", "control_rate_hz must be in (0, 1000]");
  c.max_attempt_s = p.get_double("max_attempt_s", c.max_attempt_s);
  if (!(c.max_attempt_s > 0.0)) p.fail("max_attempt_s", "must be positive");
  c.lift_hold_s = p.get_double("lift_hold_s", c.lift_hold_s);
  if (c.lift_hold_s < 0.0) p.fail("lift_hold_s", "must be >= 0");
  c.robot = p.get_string("robot", c.robot);
  c.save_failure_frames = p.get_bool("save_failure_frames", c.save_failure_frames);
  if (c.moves) {
    const Params m = p.has("movement") ? p.child("movement") : Params::empty("movement");
    auto& o = c.movement;
    o.min_translation_m = m.get_double("min_translation_m", o.min_translation_m);
    o.max_translation_m = m.get_double("max_translation_m", o.max_translation_m);
    o.min_rotation_deg = m.get_double("min_rotation_deg", o.min_rotation_deg);
    o.max_rotation_deg = m.get_double("max_rotation_deg", o.max_rotation_deg);
    o.earliest_s = m.get_double("earliest_s", o.earliest_s);
    o.latest_s = m.get_double("latest_s", o.latest_s);
    o.margin_m = m.get_double("margin_m", o.margin_m);
    if (o.min_translation_m > o.max_translation_m || o.min_rotation_deg > o.max_rotation_deg ||
        o.earliest_s > o.latest_s || o.min_translation_m < 0 || o.min_rotation_deg < 0 ||
        o.earliest_s < 0)
      p.fail("movement", "movement needs 0 <= min <= max for translation, rotation and time");
    if (p.has("movement")) m.require_all_used();
  }
  if (c.clutter()) {
    c.max_failures_in_row =
        static_cast<int>(p.get_int("max_failures_in_row", c.max_failures_in_row));
    c.max_clutter_attempts = static_cast<int>(p.get_int("max_attempts_per_run", 0));
    if (c.max_failures_in_row < 1) p.fail("max_failures_in_row", "must be >= 1");
    if (c.max_clutter_attempts == 0)
      c.max_clutter_attempts = 2 * static_cast<int>(c.objects.size()) + 5;
    if (c.max_clutter_attempts < 1) p.fail("max_attempts_per_run", "must be >= 1");
  }
  return c;
}

std::vector<GraspJob> plan_grasp_jobs(const GraspProtocolConfig& c, std::uint64_t seed) {
  std::vector<GraspJob> jobs;
  std::vector<std::vector<std::size_t>> groups;
  std::vector<std::string> labels;
  if (c.clutter()) {
    std::vector<std::size_t> all(c.objects.size());
    for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
    groups.push_back(all);
    labels.emplace_back("clutter");
  } else {
    for (std::size_t i = 0; i < c.objects.size(); ++i) {
      groups.push_back({i});
      labels.push_back(c.objects[i].set + "/" + c.objects[i].name);
    }
  }
  for (std::size_t ci = 0; ci < c.controllers.size(); ++ci) {
    for (double sigma : c.sigmas) {
      for (std::size_t g = 0; g < groups.size(); ++g) {
        for (std::int64_t t = 0; t < c.trials; ++t) {
          GraspJob j;
          j.index = static_cast<std::int64_t>(jobs.size());
          j.controller = ci;
          j.sigma = sigma;
          j.objects = groups[g];
          j.object_label = c.clutter() ? labels[g] : c.objects[groups[g][0]].name;
          j.trial = t;
          const std::uint64_t key = fnv1a_64(labels[g]);
          std::uint64_t sigma_bits = 0;
          static_assert(sizeof sigma_bits == sizeof sigma);
          std::memcpy(&sigma_bits, &sigma, sizeof sigma);
          j.placement_seed =
              derive_seed(seed, key ^ static_cast<std::uint64_t>(t) * 0x9E3779B97F4A7C15ULL, 1);
          j.error_seed = derive_seed(j.placement_seed, sigma_bits, 2);
          j.attempt_seed = derive_seed(j.error_seed, fnv1a_64(c.controllers[ci].plugin), 3);
          jobs.push_back(std::move(j));
        }
      }
    }
  }
  return jobs;
}

}  // namespace ggtwin::sim
