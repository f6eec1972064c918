// `ggtwin datagen --sensor-stats`: the twin's depth imperfections beside real frames',
// measured the same way (ggtwin/depth_statistics.h).
#pragma once

#include <cstddef>
#include <string>

#include "ggtwin/sim/datagen/dataset_generator.h"

namespace ggtwin::cli {

struct SensorStatsArgs {
  sim::datagen::DatagenOptions twin;  // the datagen settings whose frames are measured
  std::size_t twin_frames = 40;
  std::string real_dir;  // frame folders as for `eval --dataset masks:`; empty: shared real_depth
  bool json = false;
};

int run_sensor_stats(const SensorStatsArgs& args);

}  // namespace ggtwin::cli
