// Shared by the grasp-protocol CLI tests: a scenario on the test blocks with the
// model-free detector (fast, needs no shared data), running ggtwin, reading trials.
#pragma once

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "cli_process.h"
#include "test_paths.h"

namespace ggtwin::test {

inline std::string blocks_scenario(const std::string& kind, const std::string& controllers,
                                   int trials = 2, const std::string& extra_protocol = "") {
  return "name: test_" + kind + "\nseed: 7\nprotocol:\n  kind: " + kind +
         "\n  object_sets: [blocks]\n  objects_dir: " GGTWIN_TEST_SOURCE_DIR
         "/grasp_protocols/objects\n  trials: " +
         std::to_string(trials) + "\n  controllers: " + controllers + "\n" + extra_protocol +
         "world: {plugin: sim_world, placement: none}\n"
         "camera: {plugin: sim_camera, render_robot: false}\n"
         "arm: {plugin: sim_arm, start_xyz_m: [0.45, 0.0, 0.32]}\n"
         "gripper: sim_gripper\n"
         "detector: nearest_surface_detector\n"
         "controller: closed_loop\n";
}

// The JSON a `ggtwin ... --json` printed: from its first line that opens an object on
// (progress lines come before it).
inline nlohmann::json json_of(const ProcessResult& r) {
  std::istringstream in(r.output);
  std::string line, text;
  bool started = false;
  while (std::getline(in, line)) {
    if (!started && line.rfind('{', 0) == 0) started = true;
    if (started) text += line + "\n";
  }
  nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  EXPECT_FALSE(j.is_discarded()) << r.output;
  return j;
}

inline std::filesystem::path write_scenario(const std::string& name, const std::string& text) {
  const auto dir = scratch_dir(name);
  const auto file = dir / "scenario.yaml";
  std::ofstream(file) << text;
  return file;
}

inline std::vector<nlohmann::json> read_trials(const std::filesystem::path& dir) {
  std::ifstream in(dir / "trials.jsonl");
  std::vector<nlohmann::json> out;
  std::string line;
  while (std::getline(in, line))
    if (!line.empty()) out.push_back(nlohmann::json::parse(line));
  return out;
}

// The file's lines with every "timing" object removed: what must not depend on the
// machine, the thread count or the order attempts finished in.
inline std::vector<std::string> trials_without_timing(const std::filesystem::path& dir) {
  std::vector<std::string> out;
  for (auto j : read_trials(dir)) {
    j.erase("timing");
    out.push_back(j.dump());
  }
  return out;
}

// Starts ggtwin in the background; returns its pid.
inline pid_t spawn_ggtwin(const std::vector<std::string>& args, const std::filesystem::path& log) {
  const pid_t pid = fork();
  if (pid == 0) {
    const std::string exe = ggtwin_exe().string();
    std::vector<char*> argv{const_cast<char*>(exe.c_str())};
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    if (freopen(log.c_str(), "w", stdout) == nullptr) _exit(127);
    if (freopen(log.c_str(), "a", stderr) == nullptr) _exit(127);
    execv(exe.c_str(), argv.data());
    _exit(127);
  }
  return pid;
}

}  // namespace ggtwin::test
