#include <cstddef>
#include <vector>

#include "ggtwin/error.h"
#include "ggtwin/grasp_detector.h"

namespace ggtwin {

void move_flagged_grasps_last(Detection& d, const std::vector<bool>& flagged) {
  const std::size_t n = d.image_grasps.size();
  if (d.world_grasps.size() != n || d.depth_m.size() != n || flagged.size() != n)
    throw InputError("move_flagged_grasps_last: grasp lists of different lengths");
  std::vector<std::size_t> order;
  for (const bool last : {false, true})
    for (std::size_t i = 0; i < n; ++i)
      if (flagged[i] == last) order.push_back(i);
  auto permute = [&order](auto& v) {
    const auto copy = v;
    for (std::size_t i = 0; i < order.size(); ++i) v[i] = copy[order[i]];
  };
  permute(d.image_grasps);
  permute(d.world_grasps);
  permute(d.depth_m);
}

}  // namespace ggtwin
