#include "failure_classes.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <optional>

namespace ggtwin::cli {
namespace {

using Json = nlohmann::json;

// Thresholds of the rules (metres, radians, seconds; one place for all of them).
constexpr double kPushed_m = 0.015;            // the target moved this far before closing
constexpr double kTipped_rad = 0.26;           // or tipped 15 degrees
constexpr double kSlip_m = 0.01;               // slip in the fingers during the lift
constexpr double kSlip_rad = 0.26;             // or turned 15 degrees in them
constexpr double kPenetration_m = 0.002;       // deeper contact is the solver's artefact
constexpr double kNonPhysicalSpeed_mps = 4.0;  // faster than any fall or lift here
constexpr double kEdgeShare = 0.5;             // fingers over less of the object's width
constexpr double kDropped_m = 0.01;            // held this high, then lost
constexpr double kGripWindow_s = 0.25;         // grip judged over the lift's first moments
constexpr double kGravity_mps2 = 9.81;

const std::vector<FailureClass> kClasses = {
    {"perception_miss", "perception miss",
     "no grasp detected, or no object under the fingers' closing region at the decision "
     "(vertical rays over opening x finger width)"},
    {"timeout", "controller or attempt timeout",
     "the controller or the protocol ran out of time (attempt/approach timed out, view pose not "
     "reached)"},
    {"target_lost", "target lost by the tracker",
     "the object moved after the last detection the controller used (open loop), or out of view"},
    {"too_wide", "too wide for the opening",
     "the detector judged the object wider than the opening, or the object fills the whole "
     "closing region along the grasp axis"},
    {"off_graspable_part", "grasp off the object's graspable part",
     "the object covers less than half the fingers' width across the grasp axis: the pads "
     "catch an edge"},
    {"pushed_or_tipped", "object pushed or tipped before closing",
     "the target moved more than 15 mm or tipped more than 15 deg before the fingers closed"},
    {"approach_collision", "approach collision",
     "a finger touches the table or an object before the fingers start closing on it "
     "(evidence); without "
     "evidence, the FCL check of the approach finds a finger or the palm meeting one"},
    {"solver_artefact", "solver artefact",
     "while a finger touches the object: a contact penetrates more than 2 mm, or the target "
     "moves faster than 4 m/s"},
    {"no_contact", "no contact at closing",
     "neither finger touches an object when the lift starts"},
    {"one_finger", "contact on one finger only", "only one finger touches the object at the lift"},
    {"weak_grip", "grip force below what friction needs",
     "friction-cone margin 2 mu N / (m g) below 1 (N the weaker finger's normal force, median "
     "over the lift's first 0.25 s; mu the pads' and the object's friction combined)"},
    {"slip_in_lift", "slip in the lift",
     "the object moves more than 10 mm or turns more than 15 deg in the fingers while lifted"},
    {"dropped", "dropped during the lift", "held more than 10 mm up, then no longer gripped"},
    {"unexplained", "unexplained", "no rule above matched"},
};

double num(const Json& j, const char* key, double fallback = -1.0) {
  if (!j.is_object()) return fallback;
  const auto it = j.find(key);
  return it != j.end() && it->is_number() ? it->get<double>() : fallback;
}

std::string str(const Json& j, const char* key) {
  if (!j.is_object()) return {};
  const auto it = j.find(key);
  return it != j.end() && it->is_string() ? it->get<std::string>() : std::string{};
}

std::string mm(double m) {
  char b[32];
  std::snprintf(b, sizeof b, "%.0f mm", 1000.0 * m);
  return b;
}

std::string fixed(double v, int digits) {
  char b[32];
  std::snprintf(b, sizeof b, "%.*f", digits, v);
  return b;
}

// Column access into an evidence file's series; a column the file lacks (an older
// recorder) reads as no value.
struct Series {
  const Json& s;
  std::size_t n = 0;
  explicit Series(const Json& ev) : s(ev.at("series")) { n = s.at("t_s").size(); }
  [[nodiscard]] double t(std::size_t i) const { return s["t_s"][i].get<double>(); }
  [[nodiscard]] const Json& cell(const char* key, std::size_t i) const {
    static const Json none;
    const auto it = s.find(key);
    return it != s.end() && it->is_array() && i < it->size() ? (*it)[i] : none;
  }
  [[nodiscard]] std::optional<double> at(const char* key, std::size_t i) const {
    const Json& v = cell(key, i);
    if (!v.is_number()) return std::nullopt;
    return v.get<double>();
  }
  [[nodiscard]] std::optional<double> at(const char* key, std::size_t i, std::size_t k) const {
    const Json& v = cell(key, i);
    if (!v.is_array() || k >= v.size() || !v[k].is_number()) return std::nullopt;
    return v[k].get<double>();
  }
};

double stage_start(const Json& ev, const std::string& stage) {
  for (const Json& s : ev.at("stages"))
    if (s.value("stage", "") == stage) return s.value("t_s", -1.0);
  return -1.0;
}

const Json* object_facts(const Json& ev, int id) {
  for (const Json& o : ev.at("objects"))
    if (o.value("id", -2) == id) return &o;
  return nullptr;
}

FailureVerdict verdict(const char* cls, std::string detail, double t_s, bool evidence) {
  return {cls, std::move(detail), t_s, evidence};
}

// The evidence's rules up to the fingers closing (pushed or tipped, then approach
// collision); nullopt: none fired.
std::optional<FailureVerdict> before_closing(const Json& rec, const Json& ev) {
  const Series s(ev);
  const double t_close = stage_start(ev, "close");
  const double t_lift = stage_start(ev, "lift");
  const double t_moved = rec.contains("movement") ? num(rec["movement"], "at_s", -1.0) : -1.0;
  // Pushed or tipped before closing (whatever touched it first): the target's pose
  // against where it stood when the grasp was chosen (after the experiment's own
  // movement, if any).
  std::optional<std::array<double, 3>> ref;
  for (std::size_t i = 0; i < s.n; ++i) {
    const double t = s.t(i);
    if (t_close >= 0 && t >= t_close) break;
    const auto x = s.at("focus_xyz_m", i, 0), y = s.at("focus_xyz_m", i, 1),
               tilt = s.at("focus_tilt_rad", i);
    if (!x || !y || !tilt) continue;
    if (t_moved >= 0 && t <= t_moved + 0.05) continue;
    if (!ref) {
      ref = std::array<double, 3>{*x, *y, *tilt};
      continue;
    }
    const double moved = std::hypot(*x - (*ref)[0], *y - (*ref)[1]);
    const double tipped = *tilt - (*ref)[2];
    if (moved > kPushed_m || tipped > kTipped_rad) {
      std::string by;
      for (const char* f : {"left", "right"}) {
        const std::string key = std::string(f) + "_points";
        for (std::size_t k = 0; k <= i; ++k)
          if (s.at(key.c_str(), k).value_or(0) > 0) {
            by = std::string(" by the ") + f + " finger";
            break;
          }
        if (!by.empty()) break;
      }
      return verdict("pushed_or_tipped",
                     (moved > kPushed_m ? "moved " + mm(moved)
                                        : "tipped " + fixed(tipped * 57.2958, 0) + " deg") +
                         by + " before the fingers closed",
                     t, true);
    }
  }
  // Otherwise a finger touching anything before the fingers close on it is a
  // collision on the way in.
  // Until the fingers have closed 2 mm from the width they came down at, a contact
  // came from the descent, not from the grip (the controller may switch to closing
  // in the very cycle a finger lands).
  double open_w = 0.0;
  for (std::size_t i = 0; i < s.n && (t_close < 0 || s.t(i) < t_close); ++i)
    open_w = s.at("width_m", i).value_or(open_w);
  for (std::size_t i = 0; i < s.n; ++i) {
    const double t = s.t(i);
    if (t_lift >= 0 && t >= t_lift) break;
    if (t_close >= 0 && t >= t_close && s.at("width_m", i).value_or(0.0) < open_w - 0.002) break;
    for (const char* f : {"left", "right"}) {
      const std::string side(f);
      if (s.at((side + "_points").c_str(), i).value_or(0) > 0) {
        const int id = static_cast<int>(s.at((side + "_object").c_str(), i).value_or(-1));
        const int focus = static_cast<int>(s.at("focus_object", i).value_or(-1));
        const Json* o = object_facts(ev, id);
        const std::string name = o ? o->value("name", "?") : "?";
        const double n = s.at((side + "_force_n").c_str(), i).value_or(0);
        return verdict(
            "approach_collision",
            side + " finger lands on " +
                (id == focus ? "the target (" + name + ")" : "another object (" + name + ")") +
                " before the fingers close (" + fixed(n, 0) + " N)",
            t, true);
      }
    }
    if (s.at("fingers_table_points", i).value_or(0) > 0)
      return verdict("approach_collision", "a finger meets the table before the fingers close", t,
                     true);
  }
  return std::nullopt;
}

// The evidence's rules from the fingers closing on (solver artefact, contacts at the
// lift, grip, slip, drop); nullopt: none fired.
std::optional<FailureVerdict> from_closing(const Json& rec, const Json& ev) {
  const Series s(ev);
  const double t_close = stage_start(ev, "close");
  const double t_lift = stage_start(ev, "lift");
  // Solver artefacts while the hand works the object: from closing on, while a finger
  // still touches it (an object dropped onto the table sinks into it on impact, after
  // the failure, not as its cause).
  for (std::size_t i = 0; i < s.n; ++i) {
    const double t = s.t(i);
    if (t_close >= 0 && t < t_close) continue;
    if (s.at("left_points", i).value_or(0) == 0 && s.at("right_points", i).value_or(0) == 0)
      continue;
    const double pen = s.at("penetration_m", i).value_or(0.0);
    const double speed = s.at("focus_speed_mps", i).value_or(0.0);
    if (pen > kPenetration_m) {
      const Json& with = s.cell("penetration_with", i);
      return verdict("solver_artefact",
                     "contact penetration " + fixed(1000 * pen, 1) + " mm" +
                         (with.is_string() ? " (object with " + with.get<std::string>() + ")" : ""),
                     t, true);
    }
    if (speed > kNonPhysicalSpeed_mps)
      return verdict("solver_artefact", "target speed " + fixed(speed, 1) + " m/s", t, true);
  }
  if (t_lift < 0) return std::nullopt;
  // Contacts as the lift starts (the last cycle of closing).
  std::size_t i_lift = 0;
  while (i_lift + 1 < s.n && s.t(i_lift + 1) <= t_lift) ++i_lift;
  const double lp = s.at("left_points", i_lift).value_or(0),
               rp = s.at("right_points", i_lift).value_or(0);
  if (lp == 0 && rp == 0) {
    return verdict("no_contact",
                   "neither finger touches an object as the lift starts (width " +
                       mm(s.at("width_m", i_lift).value_or(0)) + ")",
                   t_lift, true);
  }
  if (lp == 0 || rp == 0)
    return verdict("one_finger",
                   std::string("only the ") + (lp > 0 ? "left" : "right") +
                       " finger touches an object as the lift starts",
                   t_lift, true);
  // Friction margin over the lift's first moments: the best the grip achieved.
  const int focus = static_cast<int>(s.at("focus_object", i_lift).value_or(-1));
  const Json* facts = object_facts(ev, focus);
  double margin = -1.0, mu = 0.0, mass = 0.0, n_min = 0.0;
  if (facts != nullptr) {
    mass = num(*facts, "mass_kg", 0.0);
    // The friction in force when the lift began (a replay may have changed it).
    const double mu_object = num(*facts, "friction_at_lift", num(*facts, "friction", 0.0));
    mu = std::min(10.0, mu_object * num(ev, "finger_friction", 0.0));
    std::vector<double> weaker;  // the weaker finger's force, cycle by cycle
    for (std::size_t i = i_lift; i < s.n && s.t(i) <= t_lift + kGripWindow_s; ++i)
      weaker.push_back(
          std::min(s.at("left_force_n", i).value_or(0), s.at("right_force_n", i).value_or(0)));
    if (!weaker.empty()) {
      std::nth_element(weaker.begin(), weaker.begin() + weaker.size() / 2, weaker.end());
      n_min = weaker[weaker.size() / 2];
    }
    if (mass > 0) margin = 2.0 * mu * n_min / (mass * kGravity_mps2);
  }
  // Slip and drop in the lift.
  std::optional<FailureVerdict> slip, drop;
  double held_z0 = -1;
  for (std::size_t i = i_lift; i < s.n; ++i) {
    const double t = s.t(i);
    const double sm = s.at("slip_m", i).value_or(0), sr = s.at("slip_rad", i).value_or(0);
    const bool gripped =
        s.at("left_points", i).value_or(0) > 0 && s.at("right_points", i).value_or(0) > 0;
    const double z = s.at("tool_xyz_m", i, 2).value_or(0);
    if (held_z0 < 0) held_z0 = z;
    if (!slip && gripped && (sm > kSlip_m || sr > kSlip_rad))
      slip = verdict("slip_in_lift",
                     sm > kSlip_m
                         ? "slid " + mm(sm) + " in the fingers (translation)"
                         : "turned " + fixed(sr * 57.2958, 0) + " deg in the fingers (rotation)",
                     t, true);
    if (!drop && !gripped && z - held_z0 > kDropped_m)
      drop = verdict("dropped", "dropped after " + mm(z - held_z0) + " of lift", t, true);
  }
  const std::string grip = "margin " + fixed(margin, 2) + " (mu " + fixed(mu, 2) + ", N " +
                           fixed(n_min, 1) + " N, m " + fixed(mass, 3) + " kg)";
  if (margin >= 0 && margin < 1.0 && (slip || drop || !rec.value("success", false)))
    return verdict("weak_grip", "friction-cone " + grip, t_lift, true);
  if (slip && (!drop || slip->t_s <= drop->t_s)) {
    slip->detail += "; " + grip;
    return slip;
  }
  if (drop) {
    drop->detail += "; " + grip;
    return drop;
  }
  return std::nullopt;
}

}  // namespace

const std::vector<FailureClass>& failure_classes() { return kClasses; }

FailureVerdict classify_failure(const Json& rec, const Json* ev) {
  const std::string outcome = rec.value("outcome", "");
  const Json& g = rec.contains("grasp") ? rec["grasp"] : Json();
  const double t_decision = num(g, "frame_time_s", -1.0);
  if (!g.is_object())
    return verdict("perception_miss", "the detector found no grasp (" + outcome + ")", -1, false);
  if (outcome == "attempt timed out" || outcome == "approach timed out" ||
      outcome == "view pose not reached")
    return verdict("timeout", outcome, -1, false);
  const Json& site = rec.contains("grasp_site") ? rec["grasp_site"] : Json();
  if (site.is_object() && str(site, "object").empty()) {
    const double d = num(site, "nearest_object_m", -1);
    return verdict("perception_miss",
                   d < 0 ? "no object within 100 mm of the grasp"
                         : "no object under the fingers; nearest " + str(site, "nearest_object") +
                               " " + mm(d) + " away",
                   t_decision, false);
  }
  if (rec.contains("movement")) {
    const double at = num(rec["movement"], "at_s", -1);
    if (rec.value("controller", "") == "open_loop" && t_decision >= 0 && at > t_decision)
      return verdict("target_lost",
                     "the object moved " + mm(num(rec["movement"], "translation_m", 0)) + " at " +
                         fixed(at, 2) + " s, after the only detection at " + fixed(t_decision, 2) +
                         " s",
                     at, false);
  }
  for (const Json& h : rec.value("hints", Json::array()))
    if (h.is_string() && h.get<std::string>().rfind("object moved out of view", 0) == 0)
      return verdict("target_lost", h.get<std::string>(), -1, false);
  const Json& check = g.contains("detector_check") ? g["detector_check"] : Json();
  if (str(check, "check") == "too_wide")
    return verdict(
        "too_wide",
        "the detector saw " + mm(num(check, "object_extent_m", 0)) + " of object across the grasp",
        t_decision, false);
  if (site.is_object() && num(site, "along_extent_m", 0) >= num(site, "opening_m", 1e9))
    return verdict("too_wide",
                   str(site, "object") + " fills the whole " + mm(num(site, "opening_m", 0)) +
                       " opening along the grasp axis",
                   t_decision, false);
  if (site.is_object() &&
      num(site, "across_extent_m", 0) < kEdgeShare * num(site, "finger_width_m", 0))
    return verdict("off_graspable_part",
                   "the fingers meet only " + mm(num(site, "across_extent_m", 0)) + " of " +
                       str(site, "object") + " across their " + mm(num(site, "finger_width_m", 0)) +
                       " width",
                   t_decision, false);
  const Json& fcl = rec.contains("fcl_approach") ? rec["fcl_approach"] : Json();
  // The FCL check predicts the approach; where evidence was kept it says what happened.
  if (ev == nullptr && fcl.is_object() && fcl.value("collides", false)) {
    const std::string obstacle = str(fcl, "obstacle");
    const std::string target = str(site, "object");
    const std::string what = obstacle == "table"  ? "the table"
                             : obstacle == target ? "the target (" + obstacle + ")"
                                                  : "another object (" + obstacle + ")";
    return verdict("approach_collision",
                   str(fcl, "part") + " with " + what + " after " + mm(num(fcl, "travelled_m", 0)) +
                       " of descent",
                   -1, false);
  }
  if (ev != nullptr) {
    if (auto v = before_closing(rec, *ev)) return *v;
    if (auto v = from_closing(rec, *ev)) return *v;
  }
  // A real attempt keeps no physics: the operator's word (and note), else the gripper's
  // width after the lift against its closed-empty width.
  if (rec.value("rig", "") == "real") {
    const std::string note =
        rec.contains("operator") ? str(rec["operator"], "note") : std::string();
    const std::string said = note.empty() ? std::string() : " (\"" + note + "\")";
    const Json& gc = rec.contains("gripper_check") ? rec["gripper_check"] : Json();
    if (outcome == "dropped")
      return verdict("dropped", "the operator saw it dropped" + said, -1, false);
    if (outcome == "collision")
      return verdict("approach_collision", "the operator saw a collision" + said, -1, false);
    if (outcome == "missed")
      return verdict("no_contact",
                     "the fingers closed to " + mm(num(gc, "width_m", 0)) +
                         " (empty: " + mm(num(gc, "closed_empty_width_m", 0)) + ")" + said,
                     -1, false);
  }
  // Without evidence (or where it said nothing decisive): the lift test's own findings.
  const Json& lift = rec.contains("lift") ? rec["lift"] : Json();
  if (outcome == "no object touches the fingers")
    return verdict("no_contact", "the lift test found nothing between the fingers", -1, false);
  if (lift.is_object() && lift.value("touches_left", false) != lift.value("touches_right", false))
    return verdict("one_finger", "the lift test found one finger on the object", -1, false);
  if (num(lift, "slip_m", 0) > kSlip_m)
    return verdict("slip_in_lift", "slid " + mm(num(lift, "slip_m", 0)) + " in the fingers", -1,
                   false);
  if (num(lift, "held_to_m", 0) > kDropped_m && outcome != "held")
    return verdict("dropped", "dropped after " + mm(num(lift, "held_to_m", 0)) + " of lift", -1,
                   false);
  return verdict("unexplained", outcome, -1, ev != nullptr);
}

}  // namespace ggtwin::cli
