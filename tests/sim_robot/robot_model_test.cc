// The Mico + KG-2 URDF written from the DH facts: loads, has the expected structure,
// its kinematics equal the DH chain, its Jacobian equals finite differences, and broken
// descriptions are refused naming the file and the element.
#include "ggtwin/sim/robot_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <random>
#include <regex>

#include "bare_bullet_world.h"
#include "ggtwin/error.h"
#include "ggtwin/sim/robot_multibody.h"
#include "test_paths.h"

namespace {

using ggtwin::sim::RobotModel;

// The DH chain of kinova_mico_dh.md, computed here independently of the URDF.
Eigen::Isometry3d dh_chain(const Eigen::Matrix<double, 6, 1>& theta) {
  const double D1 = 0.2755, D2 = 0.2900, D3 = 0.1233, D4 = 0.0741, D5 = 0.0741, D6 = 0.1600,
               e2 = 0.0070, aa = M_PI / 6;
  const double k = std::sin(aa) / std::sin(2 * aa);
  const double d4b = D3 + k * D4, d5b = k * (D4 + D5), d6b = k * D5 + D6;
  const double d[6] = {D1, 0, -e2, -d4b, -d5b, -d6b};
  const double a[6] = {0, D2, 0, 0, 0, 0};
  const double alpha[6] = {M_PI / 2, M_PI, M_PI / 2, 2 * aa, 2 * aa, M_PI};
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  for (int i = 0; i < 6; ++i) {
    T = T * Eigen::AngleAxisd(theta[i], Eigen::Vector3d::UnitZ()) *
        Eigen::Translation3d(a[i], 0, d[i]) * Eigen::AngleAxisd(alpha[i], Eigen::Vector3d::UnitX());
  }
  return T;
}

// Kinova actuator angles -> DH angles (Kinova's DH document).
Eigen::Matrix<double, 6, 1> dh_theta(const Eigen::VectorXd& q) {
  Eigen::Matrix<double, 6, 1> t;
  t << -q[0], q[1] - M_PI / 2, q[2] + M_PI / 2, q[3], q[4] + M_PI, q[5] - M_PI / 2;
  return t;
}

const RobotModel& mico() {
  static const RobotModel m = RobotModel::from_urdf_file(ggtwin::test::robot_urdf());
  return m;
}

TEST(RobotModel, MicoUrdfLoadsWithItsLinksJointsAndLimits) {
  const RobotModel& m = mico();
  EXPECT_EQ(m.links().size(), 11U);
  EXPECT_EQ(m.joints().size(), 10U);
  EXPECT_EQ(m.dof(), 8);  // 6 arm joints + 2 fingers
  EXPECT_EQ(m.links()[0].name, "base_link");
  const auto& j2 = m.joints()[m.joint_index("joint_2")];
  EXPECT_NEAR(j2.lower, 50.0 * M_PI / 180, 1e-6);
  EXPECT_NEAR(j2.upper, 310.0 * M_PI / 180, 1e-6);
  EXPECT_EQ(m.joints()[m.joint_index("joint_1")].type, ggtwin::sim::RobotJoint::Type::continuous);
  EXPECT_EQ(m.joints()[m.joint_index("finger_joint_1")].type,
            ggtwin::sim::RobotJoint::Type::prismatic);
  double mass = 0;
  for (const auto& l : m.links()) mass += l.mass_kg;
  EXPECT_GT(mass, 3.0);
  EXPECT_LT(mass, 7.0);
  EXPECT_EQ(m.chain_dofs(m.link_index("tool_frame")).size(), 6U);
  EXPECT_THROW((void)m.link_index("nope"), ggtwin::InputError);
}

TEST(RobotModel, ToolFrameAtTheDhZeroPoseEqualsTheDhChain) {
  const RobotModel& m = mico();
  Eigen::VectorXd q = Eigen::VectorXd::Zero(m.dof());
  // theta = 0  <=>  q = (0, 90, -90, 0, -180, 90) deg.
  q.head<6>() << 0, M_PI / 2, -M_PI / 2, 0, -M_PI, M_PI / 2;
  ASSERT_TRUE(dh_theta(q).isZero(1e-12));
  const Eigen::Isometry3d T = m.T_root_link(q, m.link_index("tool_frame"));
  const Eigen::Isometry3d D = dh_chain(Eigen::Matrix<double, 6, 1>::Zero());
  EXPECT_TRUE(T.matrix().isApprox(D.matrix(), 1e-9)) << T.matrix() << "\nvs\n" << D.matrix();
}

TEST(RobotModel, ToolFrameEqualsTheDhChainAtRandomPoses) {
  const RobotModel& m = mico();
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::VectorXd q = Eigen::VectorXd::Zero(m.dof());
    for (int i = 0; i < 6; ++i) q[i] = u(rng);
    const Eigen::Isometry3d T = m.T_root_link(q, m.link_index("tool_frame"));
    EXPECT_TRUE(T.matrix().isApprox(dh_chain(dh_theta(q)).matrix(), 1e-9));
  }
}

TEST(RobotModel, CameraSits80mmAboveTheFingertipsInclined14Degrees) {
  const RobotModel& m = mico();
  const Eigen::VectorXd q = Eigen::VectorXd::Zero(m.dof());
  const auto T = m.forward_kinematics(q);
  const Eigen::Isometry3d T_tool_cam =
      T[m.link_index("tool_frame")].inverse() * T[m.link_index("camera_optical_frame")];
  EXPECT_NEAR(T_tool_cam.translation().z(), -0.080, 1e-9);
  const Eigen::Vector3d optical_axis = T_tool_cam.linear().col(2);
  EXPECT_NEAR(std::acos(optical_axis.dot(Eigen::Vector3d::UnitZ())) * 180 / M_PI, 14.0, 1e-6);
  // Inclined towards the gripper: the optical axis crosses the tool axis below the camera.
  const double side = T_tool_cam.translation().y();
  EXPECT_LT(side * optical_axis.y(), 0.0);
}

TEST(RobotModel, FingersOpenSymmetricallyAlongToolX) {
  const RobotModel& m = mico();
  Eigen::VectorXd q = Eigen::VectorXd::Zero(m.dof());
  q[m.joints()[m.joint_index("finger_joint_1")].dof] = 0.02;
  q[m.joints()[m.joint_index("finger_joint_2")].dof] = 0.02;
  const auto T = m.forward_kinematics(q);
  const Eigen::Isometry3d Tt = T[m.link_index("tool_frame")].inverse();
  EXPECT_NEAR((Tt * T[m.link_index("finger_1")]).translation().x(), 0.02, 1e-12);
  EXPECT_NEAR((Tt * T[m.link_index("finger_2")]).translation().x(), -0.02, 1e-12);
}

TEST(RobotModel, JacobianMatchesFiniteDifferences) {
  const RobotModel& m = mico();
  const int tool = m.link_index("tool_frame");
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.5, 5.0);
  for (int trial = 0; trial < 5; ++trial) {
    Eigen::VectorXd q = Eigen::VectorXd::Zero(m.dof());
    for (int i = 0; i < 6; ++i) q[i] = u(rng);
    const Eigen::Vector3d p_link(0.01, -0.02, 0.03);
    const Eigen::MatrixXd J = m.jacobian(q, tool, p_link);
    const double h = 1e-6;
    for (int d = 0; d < m.dof(); ++d) {
      Eigen::VectorXd qp = q, qm = q;
      qp[d] += h;
      qm[d] -= h;
      const Eigen::Isometry3d Tp = m.T_root_link(qp, tool), Tm = m.T_root_link(qm, tool);
      const Eigen::Vector3d v = (Tp * p_link - Tm * p_link) / (2 * h);
      const Eigen::AngleAxisd dR(Tp.linear() * Tm.linear().transpose());
      const Eigen::Vector3d w = dR.angle() * dR.axis() / (2 * h);
      EXPECT_LT((J.block<3, 1>(0, d) - v).norm(), 1e-6) << "dof " << d;
      EXPECT_LT((J.block<3, 1>(3, d) - w).norm(), 1e-6) << "dof " << d;
    }
  }
}

// Writes a broken copy of the Mico URDF and returns the error message it gives.
std::string load_error(const std::string& name, const std::string& from, const std::string& to) {
  std::ifstream in(ggtwin::test::robot_urdf());
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto pos = text.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  text.replace(pos, from.size(), to);
  const auto file = ggtwin::test::scratch_dir("robot_model_" + name) / (name + ".urdf");
  std::ofstream(file) << text;
  try {
    (void)RobotModel::from_urdf_file(file);
  } catch (const ggtwin::InputError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
    EXPECT_NE(msg.find(file.string()), std::string::npos) << msg;
    return msg;
  }
  ADD_FAILURE() << "no error for " << name;
  return {};
}

TEST(RobotModel, MissingJointParentIsRefusedNamingFileAndJoint) {
  const std::string msg =
      load_error("missing_parent", R"(<parent link="link_2"/>)", R"(<parent link="link_two"/>)");
  EXPECT_NE(msg.find("joint 'joint_3'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("link_two"), std::string::npos) << msg;
}

TEST(RobotModel, MalformedNumberIsRefusedNamingFileAndElement) {
  const std::string msg =
      load_error("bad_number", R"(<mass value="0.9"/>)", R"(<mass value="0.9kg"/>)");
  EXPECT_NE(msg.find("link 'link_2'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("<mass>"), std::string::npos) << msg;
  EXPECT_NE(msg.find("0.9kg"), std::string::npos) << msg;
  EXPECT_TRUE(std::regex_search(msg, std::regex(R"(\.urdf:\d+: )"))) << msg;
}

TEST(RobotModel, JointsThatDoNotFormATreeAreRefused) {
  // link_6 above joint_6 makes link_6 its own grandparent.
  const std::string loop =
      load_error("loop", R"(<parent link="link_5"/>)", R"(<parent link="link_6"/>)");
  EXPECT_NE(loop.find("the joints form a loop through link"), std::string::npos) << loop;
  const std::string two =
      load_error("two_parents", R"(<child link="link_3"/>)", R"(<child link="link_2"/>)");
  EXPECT_NE(two.find("link 'link_2' is the child of two joints"), std::string::npos) << two;
}

TEST(RobotModel, TextThatIsNotUtf8IsRefusedBeforeTheXmlParserSeesIt) {
  // A multi-byte lead at the very end made TinyXML read past the text.
  for (const std::string& tail : {std::string("\xe5"), std::string("\xff"), std::string("a\0b", 3),
                                  std::string("\xed\xa0\x80")}) {
    try {
      (void)RobotModel::from_urdf_string("<robot name='r'><link name='a'/></robot>" + tail,
                                         "bad.urdf");
      ADD_FAILURE() << "accepted";
    } catch (const ggtwin::InputError& e) {
      EXPECT_NE(std::string(e.what()).find("not UTF-8 text"), std::string::npos) << e.what();
    }
  }
  // Well-formed multi-byte text is fine.
  EXPECT_NO_THROW((void)RobotModel::from_urdf_string(
      "<robot name='r\xc3\xa9'><link name='\xe2\x82\xac'/></robot>", "ok.urdf"));
}

TEST(RobotModel, BadMeshPathIsRefusedNamingFileAndLink) {
  const std::string msg =
      load_error("bad_mesh", R"(<geometry><box size="0.09 0.06 0.04"/></geometry>)",
                 R"(<geometry><mesh filename="meshes/palm.stl"/></geometry>)");
  EXPECT_NE(msg.find("link 'tool_frame'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("meshes/palm.stl"), std::string::npos) << msg;
}

TEST(RobotMultiBody, BulletLinkPosesEqualTheModelKinematics) {
  ggtwin::test::BareBulletWorld w;
  ggtwin::sim::RobotSpawnOptions opts;
  opts.T_world_base.translation() = Eigen::Vector3d(0.1, -0.2, 0.05);
  ggtwin::sim::RobotMultiBody robot(mico(), w.world, opts);
  EXPECT_EQ(robot.multibody().getNumLinks(), 8);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(1.0, 5.0);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(mico().dof());
  for (int i = 0; i < 6; ++i) q[i] = u(rng);
  q[6] = 0.01;
  q[7] = 0.03;
  robot.set_positions(q);
  EXPECT_TRUE(robot.positions().isApprox(q, 1e-6));
  for (std::size_t l = 0; l < mico().links().size(); ++l) {
    const Eigen::Isometry3d a = robot.T_world_link(static_cast<int>(l));
    const Eigen::Isometry3d b = robot.T_world_link_bullet(static_cast<int>(l));
    EXPECT_LT((a.translation() - b.translation()).norm(), 1e-5) << mico().links()[l].name;
    EXPECT_TRUE(a.linear().isApprox(b.linear(), 1e-5)) << mico().links()[l].name;
  }
}

}  // namespace
