// Runs one job of a grasp experiment (one attempt, or one clutter run of several) on
// a rig of its own and returns its trial records, one JSON object per attempt.
// Everything outside each record's "timing" depends only on the job (its seeds).
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <vector>

#include "ggtwin/plugin_registry.h"
#include "ggtwin/scenario.h"
#include "grasp_protocol_config.h"

namespace ggtwin::sim {

struct JobContext {
  const GraspProtocolConfig& config;
  const Scenario& scenario;
  const PluginRegistry& registry;
  std::filesystem::path frames_dir;  // failed attempts' depth frames; empty: not saved
  EvidenceRecording evidence = EvidenceRecording::none;
  std::filesystem::path evidence_dir;  // where kept evidence goes; empty: not written
  // A replay's change (null: none) to attempt `what_if_attempt` of the job, and
  // whether the job stops after that attempt.
  const WhatIf* what_if = nullptr;
  int what_if_attempt = 0;
  bool stop_after_what_if = false;
};

std::vector<nlohmann::json> run_grasp_job(const JobContext& context, const GraspJob& job);

// Builds `job`'s rig and checks it as run_grasp_job would (a simulated world, the
// protocol's robot, a hand the grasp checks can use), then discards it: a bad
// configuration is a ConfigError before the run writes anything.
void check_grasp_job_setup(const JobContext& context, const GraspJob& job);

// The scenario a job builds its rig from: every role's parameters deep-copied (rigs
// on other threads read their own), the controller replaced by the job's variant.
Scenario job_scenario(const Scenario& base, const ControllerVariant& controller);

}  // namespace ggtwin::sim
