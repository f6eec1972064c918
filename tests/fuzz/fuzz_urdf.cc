// A robot description's URDF text (urdfdom's parser, then the model's own checks of
// links, joints, limits and meshes): refused with an InputError, or a model whose links
// are in topological order with every joint's dof in range.
#include <string>

#include "fuzz_input.h"
#include "ggtwin/sim/robot_model.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  static const auto base = ggtwin::fuzz::scratch_file("_robot");
  ggtwin::fuzz::expect_refusal_or_success([&] {
    const auto robot = ggtwin::sim::RobotModel::from_urdf_string(text, "fuzz.urdf", base);
    if (robot.links().empty()) std::abort();
    for (const auto& j : robot.joints())
      if (j.dof >= robot.dof()) std::abort();
  });
  return 0;
}
