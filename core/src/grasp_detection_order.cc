#include <algorithm>
#include <cstddef>
#include <numeric>
#include <vector>

#include "ggtwin/error.h"
#include "ggtwin/grasp_detector.h"

namespace ggtwin {

void order_grasps_by_rank(Detection& d, const std::vector<int>& rank) {
  const std::size_t n = d.image_grasps.size();
  if (d.world_grasps.size() != n || d.depth_m.size() != n || rank.size() != n ||
      !(d.checks.empty() || d.checks.size() == n))
    throw InputError("order_grasps_by_rank: grasp lists of different lengths");
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&rank](std::size_t a, std::size_t b) { return rank[a] < rank[b]; });
  auto permute = [&order](auto& v) {
    const auto copy = v;
    for (std::size_t i = 0; i < order.size(); ++i) v[i] = copy[order[i]];
  };
  permute(d.image_grasps);
  permute(d.world_grasps);
  permute(d.depth_m);
  if (!d.checks.empty()) permute(d.checks);
}

}  // namespace ggtwin
