// Params in describe mode: every read is recorded with its type, default, unit and
// meaning; required keys read as placeholders; outside describe mode nothing changes.
#include <gtest/gtest.h>

#include <cmath>

#include "ggtwin/error.h"
#include "ggtwin/params.h"

namespace ggtwin {
namespace {

const ParamRecord* find(const ParamRecorder& r, const std::string& key) {
  for (const ParamRecord& p : r.records())
    if (p.key == key) return &p;
  return nullptr;
}

TEST(ParamsDescribe, RecordsTypeDefaultUnitAndMeaningOfEachRead) {
  auto rec = std::make_shared<ParamRecorder>();
  const Params p = Params::describe_into(rec);
  EXPECT_TRUE(p.describing());
  EXPECT_DOUBLE_EQ(p.get_double("step_s", 0.004, "the step"), 0.004);
  EXPECT_EQ(p.get_int("top_k", 3, "grasps"), 3);
  EXPECT_FALSE(p.get_bool("loop", false, "play again"));
  EXPECT_EQ(p.get_string("robot", "mico", "the robot"), "mico");
  EXPECT_EQ(p.get_vector("base_xyz_m", Eigen::Vector3d(0.15, 0, 0), "base").size(), 3);
  EXPECT_FALSE(p.get_double_opt("view_tool_z_m", "look from").has_value());
  ASSERT_EQ(rec->records().size(), 6u);
  const ParamRecord& r = rec->records()[0];
  EXPECT_EQ(r.key, "step_s");
  EXPECT_EQ(r.type, "number");
  EXPECT_EQ(r.default_value, "0.004");
  EXPECT_EQ(r.unit, "s");
  EXPECT_EQ(r.meaning, "the step");
  EXPECT_EQ(find(*rec, "top_k")->type, "integer");
  EXPECT_EQ(find(*rec, "top_k")->unit, "");
  EXPECT_EQ(find(*rec, "loop")->default_value, "false");
  EXPECT_EQ(find(*rec, "robot")->default_value, "mico");
  EXPECT_EQ(find(*rec, "base_xyz_m")->type, "number[3]");
  EXPECT_EQ(find(*rec, "base_xyz_m")->default_value, "[0.15, 0, 0]");
  EXPECT_EQ(find(*rec, "view_tool_z_m")->default_value, "none");
}

TEST(ParamsDescribe, NumbersShowAsTheShortestTextThatReadsBack) {
  auto rec = std::make_shared<ParamRecorder>();
  const Params p = Params::describe_into(rec);
  (void)p.get_double("a", 20.0, "a");
  (void)p.get_double("b", 1e-4, "b");
  (void)p.get_double("c", M_PI, "c");
  (void)p.get_double("d", 1.0 / 240.0, "d");
  EXPECT_EQ(find(*rec, "a")->default_value, "20");
  EXPECT_EQ(find(*rec, "b")->default_value, "0.0001");
  EXPECT_EQ(find(*rec, "c")->default_value, "3.141592654");
  EXPECT_EQ(find(*rec, "d")->default_value, "0.004166666667");
}

TEST(ParamsDescribe, RequiredKeysReadAsPlaceholders) {
  auto rec = std::make_shared<ParamRecorder>();
  const Params p = Params::describe_into(rec);
  EXPECT_EQ(p.get_path("folder", kRequired, "images"), std::filesystem::path());
  EXPECT_DOUBLE_EQ(p.get_double("fx", kRequired, "focal length"), 0.0);
  EXPECT_EQ(p.get_string("name"), "");
  const Eigen::VectorXd xyz = p.get_vector("xyz_m", 3);
  EXPECT_EQ(xyz.size(), 3);
  EXPECT_TRUE(xyz.isZero());
  EXPECT_EQ(find(*rec, "folder")->default_value, "required");
  EXPECT_EQ(find(*rec, "folder")->type, "path");
  EXPECT_EQ(find(*rec, "name")->meaning, "");  // recorded, and its missing meaning shows
}

TEST(ParamsDescribe, ShownDefaultReplacesAComputedOne) {
  auto rec = std::make_shared<ParamRecorder>();
  const Params p = Params::describe_into(rec);
  (void)p.get_int("drop_seed", 12345, {"drop seed", "the run's seed"});
  EXPECT_EQ(find(*rec, "drop_seed")->default_value, "the run's seed");
}

TEST(ParamsDescribe, AKeyReadTwiceKeepsItsFirstRecordAndGainsAMeaning) {
  auto rec = std::make_shared<ParamRecorder>();
  const Params p = Params::describe_into(rec);
  (void)p.get_double("rate_hz", 100.0);
  (void)p.get_double("rate_hz", 1.0, "commands per second");
  ASSERT_EQ(rec->records().size(), 1u);
  EXPECT_EQ(rec->records()[0].default_value, "100");
  EXPECT_EQ(rec->records()[0].unit, "Hz");
  EXPECT_EQ(rec->records()[0].meaning, "commands per second");
}

TEST(ParamsDescribe, ChildMapsPrefixTheirKeys) {
  auto rec = std::make_shared<ParamRecorder>();
  const Params p = Params::describe_into(rec);
  (void)p.child("movement").get_double("distance_m", 0.1, "how far");
  ASSERT_EQ(rec->records().size(), 1u);
  EXPECT_EQ(rec->records()[0].key, "movement.distance_m");
  EXPECT_EQ(rec->records()[0].unit, "m");
}

TEST(ParamsDescribe, ValidationStillFails) {
  const Params p = Params::describe_into(std::make_shared<ParamRecorder>());
  EXPECT_THROW(p.fail("rate_hz", "must be positive"), ConfigError);
}

TEST(ParamsDescribe, OutsideDescribeModeReadsAreUnchanged) {
  const Params p =
      Params::from_yaml("step_s: 0.002\nfx: 400\nnames: [a, b]\n", "test.yaml", "/base");
  EXPECT_FALSE(p.describing());
  EXPECT_DOUBLE_EQ(p.get_double("step_s", 0.004, "the step"), 0.002);
  EXPECT_DOUBLE_EQ(*p.get_double_opt("fx", "focal length"), 400.0);
  EXPECT_EQ(p.get_names("names", "names").size(), 2u);
  EXPECT_TRUE(p.get_names("absent").empty());
  EXPECT_THROW((void)p.get_double("fy", kRequired, "focal length"), ConfigError);
  EXPECT_THROW((void)p.get_path("folder"), ConfigError);
  EXPECT_NO_THROW(p.require_all_used());
}

TEST(ParamsDescribe, UnitsComeFromTheKeysSuffix) {
  EXPECT_EQ(param_unit("table_top_z_m"), "m");
  EXPECT_EQ(param_unit("close_time_s"), "s");
  EXPECT_EQ(param_unit("pose_gain_per_s"), "1/s");
  EXPECT_EQ(param_unit("max_linear_mps"), "m/s");
  EXPECT_EQ(param_unit("gravity_mps2"), "m/s²");
  EXPECT_EQ(param_unit("max_yaw_radps"), "rad/s");
  EXPECT_EQ(param_unit("camera_rpy_rad"), "rad");
  EXPECT_EQ(param_unit("align_step_deg"), "deg");
  EXPECT_EQ(param_unit("rate_hz"), "Hz");
  EXPECT_EQ(param_unit("stop_force_n"), "N");
  EXPECT_EQ(param_unit("crop_px"), "px");
  EXPECT_EQ(param_unit("mass_kg"), "kg");
  EXPECT_EQ(param_unit("gap_mm"), "mm");
  EXPECT_EQ(param_unit("threads"), "");
  EXPECT_EQ(param_unit("_m"), "");
}

}  // namespace
}  // namespace ggtwin
