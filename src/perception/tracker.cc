#include "perception/tracker.h"

#include <algorithm>
#include <tuple>

namespace swarmnav {

void Tracker::Reset() {
  tracks_.clear();
  next_id_ = 0;
  time_ = 0.0;
  started_ = false;
}

void Tracker::Update(const std::vector<Disc>& detections, double time) {
  const double dt = started_ ? time - time_ : 0.0;
  time_ = time;
  started_ = true;
  // Predict.
  std::vector<Vec2> predicted(tracks_.size());
  for (size_t i = 0; i < tracks_.size(); ++i) predicted[i] = tracks_[i].position + tracks_[i].velocity * dt;

  // Greedy association in ascending distance inside the gate.
  std::vector<std::tuple<double, int, int>> pairs;
  const double gate2 = params_.gate * params_.gate;
  for (int i = 0; i < static_cast<int>(tracks_.size()); ++i)
    for (int j = 0; j < static_cast<int>(detections.size()); ++j) {
      const double d2 = NormSq(detections[j].centre - predicted[i]);
      if (d2 <= gate2) pairs.emplace_back(d2, i, j);
    }
  std::sort(pairs.begin(), pairs.end());
  std::vector<int> det_of(tracks_.size(), -1);
  std::vector<bool> used(detections.size(), false);
  for (const auto& [d2, i, j] : pairs) {
    if (det_of[i] >= 0 || used[j]) continue;
    det_of[i] = j;
    used[j] = true;
  }

  std::vector<Track> kept;
  kept.reserve(tracks_.size() + detections.size());
  for (size_t i = 0; i < tracks_.size(); ++i) {
    Track t = tracks_[i];
    if (det_of[i] < 0) {
      if (++t.misses > params_.max_misses) continue;
      t.position = predicted[i];
      kept.push_back(t);
      continue;
    }
    const Disc& z = detections[det_of[i]];
    if (t.hits == 1 && dt > 0.0 &&
        (params_.velocity_gate <= 0.0 || Norm(z.centre - t.position) <= params_.velocity_gate)) {
      t.velocity = (z.centre - t.position) / dt;  // two-point initiation
      t.position = z.centre;
    } else {
      const Vec2 innovation = z.centre - predicted[i];
      t.position = predicted[i] + innovation * params_.alpha;
      const bool jump = params_.velocity_gate > 0.0 && Norm(innovation) > params_.velocity_gate;
      if (dt > 0.0 && !jump) t.velocity += innovation * (params_.beta / dt);
    }
    t.velocity = ClampNorm(t.velocity, params_.max_speed);
    if (!t.moved && Norm(t.position - t.origin) > params_.move_distance) t.moved = true;
    t.radius += params_.radius_gain * (z.radius - t.radius);
    ++t.hits;
    t.misses = 0;
    t.stamp = time;
    kept.push_back(t);
  }
  for (size_t j = 0; j < detections.size(); ++j) {
    if (used[j]) continue;
    Track t;
    t.id = next_id_++;
    t.position = detections[j].centre;
    t.origin = t.position;
    t.radius = detections[j].radius;
    t.hits = 1;
    t.stamp = time;
    kept.push_back(t);
  }
  tracks_ = std::move(kept);
}

}  // namespace swarmnav
