#include "planners/planner.h"

#include <algorithm>
#include <vector>

namespace swarmnav {

void MakeLocalViewSelf(const SelfState& self, const SensingParams& sensing, LocalView& view) {
  view.self = self;
  view.radius = sensing.radius;
  view.max_speed = sensing.max_speed;
  view.pref_velocity = DesiredVelocity(self.position, self.goal, sensing.max_speed, self.at_goal);
}

void MakeLocalView(const SelfState& self, std::span<const Neighbor> candidates, const SensingParams& sensing,
                   LocalView& view) {
  MakeLocalViewSelf(self, sensing, view);
  view.neighbors.clear();
  // The `max_neighbors` smallest (distance², position in `candidates`): nearest first, ties in the
  // candidates' order, so a list that is already the nearest few in that order (World::PerceiveNearest)
  // comes out unchanged.
  const double r2 = sensing.range * sensing.range;
  const size_t max_neighbors = static_cast<size_t>(std::max(0, sensing.max_neighbors));
  struct Item {  // (distance², position in `candidates`), ordered as that pair; trivial, so not zeroed
    double d2;
    int i;
    bool operator<(const Item& o) const { return d2 < o.d2 || (!(o.d2 < d2) && i < o.i); }
  };
  Item small[64];  // no allocation for the usual few candidates
  std::vector<Item> large;
  Item* near = small;
  if (candidates.size() > std::size(small)) {
    large.resize(candidates.size());
    near = large.data();
  }
  size_t count = 0;
  bool sorted = true;  // the candidates in range already come nearest first (ties: in index order anyway)
  for (int i = 0; i < static_cast<int>(candidates.size()); ++i) {
    const double d2 = NormSq(candidates[i].position - self.position);
    if (!(d2 <= r2)) continue;
    sorted = sorted && (count == 0 || !(d2 < near[count - 1].d2));
    near[count++] = {d2, i};
  }
  const size_t m = std::min(count, max_neighbors);
  if (sorted && count == candidates.size()) {  // a list already nearest first, all in range: its first m
    view.neighbors.assign(candidates.begin(), candidates.begin() + static_cast<std::ptrdiff_t>(m));
    return;
  }
  if (!sorted) std::partial_sort(near, near + m, near + count);
  for (size_t k = 0; k < m; ++k) view.neighbors.push_back(candidates[near[k].i]);
}

}  // namespace swarmnav
