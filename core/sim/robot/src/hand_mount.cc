#include "ggtwin/sim/hand_mount.h"

#include <tinyxml.h>

#include <set>

#include "ggtwin/error.h"
#include "ggtwin/sim/robot_model.h"

namespace ggtwin::sim {
namespace {

struct Doc {
  TiXmlDocument xml;
  TiXmlElement* robot = nullptr;
};

void load(Doc& d, const std::filesystem::path& file) {
  if (!d.xml.LoadFile(file.string()))
    throw InputError(file.string() + ": cannot read the robot description (" +
                     std::string(d.xml.ErrorDesc()) + ")");
  d.robot = d.xml.RootElement();
  if (d.robot == nullptr || d.robot->ValueStr() != "robot")
    throw InputError(file.string() + ": the root element is not <robot>");
}

// Every <mesh filename="..."> below `e` made absolute against `dir` (package:// and
// ${VAR} names are left to the URDF loader, which reports them).
void absolute_meshes(TiXmlElement* e, const std::filesystem::path& dir) {
  for (TiXmlElement* c = e->FirstChildElement(); c != nullptr; c = c->NextSiblingElement()) {
    if (c->ValueStr() == "mesh") {
      if (const char* f = c->Attribute("filename")) {
        const std::string name = f;
        if (!name.empty() && name.front() != '/' && name.rfind("package://", 0) != 0 &&
            name.find("${") == std::string::npos)
          c->SetAttribute("filename", (dir / name).lexically_normal().string());
      }
    }
    absolute_meshes(c, dir);
  }
}

std::set<std::string> names(const TiXmlElement* robot, const char* tag) {
  std::set<std::string> out;
  for (const TiXmlElement* e = robot->FirstChildElement(tag); e != nullptr;
       e = e->NextSiblingElement(tag))
    if (const char* n = e->Attribute("name")) out.insert(n);
  return out;
}

}  // namespace

std::string mount_hand_urdf(const std::filesystem::path& arm_urdf,
                            const std::filesystem::path& hand_urdf,
                            const std::string& flange_link) {
  Doc arm, hand;
  load(arm, arm_urdf);
  load(hand, hand_urdf);
  absolute_meshes(arm.robot, std::filesystem::absolute(arm_urdf).parent_path());
  absolute_meshes(hand.robot, std::filesystem::absolute(hand_urdf).parent_path());
  const std::set<std::string> arm_links = names(arm.robot, "link");
  const std::set<std::string> arm_joints = names(arm.robot, "joint");
  if (arm_links.count(flange_link) == 0U)
    throw InputError(arm_urdf.string() + ": no flange link '" + flange_link +
                     "' to mount the hand on");
  // The hand's root: its one link no joint has as child.
  std::set<std::string> children;
  for (const TiXmlElement* j = hand.robot->FirstChildElement("joint"); j != nullptr;
       j = j->NextSiblingElement("joint"))
    if (const TiXmlElement* c = j->FirstChildElement("child"))
      if (const char* l = c->Attribute("link")) children.insert(l);
  std::string root;
  for (const std::string& l : names(hand.robot, "link")) {
    if (arm_links.count(l) != 0U)
      throw InputError(hand_urdf.string() + ": link '" + l + "' is also a link of " +
                       arm_urdf.string() + " (does the arm already carry a hand?)");
    if (children.count(l) == 0U) {
      if (!root.empty())
        throw InputError(hand_urdf.string() + ": two root links ('" + root + "', '" + l + "')");
      root = l;
    }
  }
  if (root.empty()) throw InputError(hand_urdf.string() + ": no root link");
  for (const std::string& j : names(hand.robot, "joint"))
    if (arm_joints.count(j) != 0U)
      throw InputError(hand_urdf.string() + ": joint '" + j + "' is also a joint of " +
                       arm_urdf.string());
  for (const TiXmlElement* e = hand.robot->FirstChildElement(); e != nullptr;
       e = e->NextSiblingElement())
    arm.robot->InsertEndChild(*e);
  TiXmlElement mount("joint");
  mount.SetAttribute("name", root + "_mount");
  mount.SetAttribute("type", "fixed");
  TiXmlElement parent("parent"), child("child"), origin("origin");
  parent.SetAttribute("link", flange_link);
  child.SetAttribute("link", root);
  origin.SetAttribute("xyz", "0 0 0");
  origin.SetAttribute("rpy", "0 0 0");
  mount.InsertEndChild(parent);
  mount.InsertEndChild(child);
  mount.InsertEndChild(origin);
  arm.robot->InsertEndChild(mount);
  TiXmlPrinter printer;
  arm.xml.Accept(&printer);
  return printer.CStr();
}

std::string hand_root_link(const std::filesystem::path& hand_urdf) {
  return RobotModel::from_urdf_file(hand_urdf).links().front().name;
}

}  // namespace ggtwin::sim
