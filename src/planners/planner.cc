#include "planners/planner.h"

#include <algorithm>
#include <array>
#include <utility>

namespace swarmnav {

void MakeLocalView(const SelfState& self, std::span<const Neighbor> candidates, const SensingParams& sensing,
                   LocalView& view) {
  view.self = self;
  view.radius = sensing.radius;
  view.max_speed = sensing.max_speed;
  view.pref_velocity = DesiredVelocity(self.position, self.goal, sensing.max_speed, self.at_goal);
  view.neighbors.clear();
  // The `max_neighbors` smallest (distance², position in `candidates`): nearest first, ties in the
  // candidates' order, so a list that is already the nearest few in that order (World::PerceiveNearest)
  // comes out unchanged.
  const double r2 = sensing.range * sensing.range;
  using Item = std::pair<double, int>;
  std::array<Item, 64> small;  // no allocation for the usual few candidates
  std::vector<Item> large;
  Item* near = small.data();
  if (candidates.size() > small.size()) {
    large.resize(candidates.size());
    near = large.data();
  }
  size_t count = 0;
  for (int i = 0; i < static_cast<int>(candidates.size()); ++i) {
    const double d2 = NormSq(candidates[i].position - self.position);
    if (d2 <= r2) near[count++] = {d2, i};
  }
  const size_t m = std::min<size_t>(count, static_cast<size_t>(std::max(0, sensing.max_neighbors)));
  std::partial_sort(near, near + m, near + count);
  for (size_t k = 0; k < m; ++k) view.neighbors.push_back(candidates[near[k].second]);
}

}  // namespace swarmnav
