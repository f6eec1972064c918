// An arm and a hand, each its own URDF, joined into one robot description: the hand's
// links and joints added to the arm's, its root link fixed to the arm's flange link
// (the frames coincide: the hand's URDF roots at the face that bolts to the flange, z
// out of the arm). Mesh file names of both are made absolute, so the joined text loads
// from anywhere. The twin spawns the result as one multibody, as the real hand is one
// rigid chain with the arm.
#pragma once

#include <filesystem>
#include <string>

namespace ggtwin::sim {

// The joined URDF text. An InputError names the file where a link or joint name of the
// hand is already the arm's, the flange link is missing, or either file is unreadable.
std::string mount_hand_urdf(const std::filesystem::path& arm_urdf,
                            const std::filesystem::path& hand_urdf, const std::string& flange_link);

// The root link of a hand-alone URDF: the link mount_hand_urdf joins to the flange, and
// the top of the hand's palm (RobotHand::palm_root_link). InputError as RobotModel's.
std::string hand_root_link(const std::filesystem::path& hand_urdf);

}  // namespace ggtwin::sim
