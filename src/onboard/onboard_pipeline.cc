#include "onboard/onboard_pipeline.h"

#include <algorithm>
#include <cmath>

namespace swarmnav {

OnboardPipeline::OnboardPipeline(const OnboardConfig& config, int index)
    : name_(config.name),
      goal_(config.goal),
      stages_(config.stages),
      index_(index),
      goal_radius_(config.goal_radius),
      sensing_(config.sensing),
      perturbation_(config.pref_perturbation),
      localizer_(config.localization, 0),
      perception_(Perception::Create(config.perception)),
      controller_(AckermannController::Create(config.car)),
      approach_(GoalApproach::Create(config.approach, config.car, config.rear_axle_x)),
      escape_(StuckEscape::Create(config.escape)),
      keep_right_(config.keep_right),
      safety_(SafetyFilter::Create(config.safety, config.car, config.rear_axle_x)),
      sensor_offset_(config.perception.sensor_offset),
      range_min_(std::max(config.perception.range_min, 0.0)),
      self_velocity_command_(config.self_velocity_command),
      truth_neighbors_(config.truth_neighbors) {}

void OnboardPipeline::Reset(uint64_t seed) {
  localizer_.Reset(seed * 7919u + static_cast<uint64_t>(index_) * 104729u + 1u);
  rng_.seed(seed * 6151u + static_cast<uint64_t>(index_) * 3571u + 2u);
  perception_.Reset();
  truth_.clear();
  controller_.Reset();
  approach_.Reset();
  escape_.Reset();
  safety_.Reset();
  ring_.clear();
  fixed_points_.clear();
  previous_fixed_.clear();
  has_previous_ = false;
  applied_ = {};
  scan_points_.clear();
  moving_points_.clear();
  estimate_ = {};
  at_goal_ = false;
  last_command_ = {};
}

void OnboardPipeline::Perceive(const CarMeasurement& m, LocalView& view) {
  localizer_.Observe(m.time, m.pose, m.velocity, m.yaw_rate);
  estimate_ = localizer_.Estimate(m.time);
  perception_.Update(m.scan, estimate_.pose, m.time);
  if (truth_neighbors_) truth_ = m.truth;
  // The scan's returns for the SafetyFilter, in the chassis frame; a return within kMoverSlack of a
  // moving object's disc (another car, a pedestrian) goes to moving_points_ too.
  constexpr double kMoverSlack = 0.05;  // [m]
  movers_.clear();  // (centre in the chassis frame, squared reach)
  for (const Neighbor& n : perception_.neighbors())
    if (n.kind != Neighbor::Kind::kStaticObstacle) {
      const double reach = n.radius + kMoverSlack;
      movers_.push_back({Rotated(n.position - estimate_.pose.position, -estimate_.pose.heading), reach * reach});
    }
  ring_.resize(m.scan.ranges.size());
  for (size_t i = 0; i < m.scan.ranges.size(); ++i) {
    RingReturn& r = ring_[i];
    r.valid = m.scan.ranges[i] >= range_min_;
    if (!r.valid) continue;
    r.point = sensor_offset_ + FromPolar(m.scan.ranges[i], m.scan.angles[i]);
    r.moving = std::any_of(movers_.begin(), movers_.end(),
                           [&](const auto& c) { return NormSq(r.point - c.first) <= c.second; });
  }
  FilterPoints(ring_, safety_.params(), scan_points_, moving_points_, &fixed_points_);
  if (stages_.safety_filter && safety_.params().previous_scan != 0.0) {
    // The previous scan's static returns, carried into this chassis frame by the command applied since.
    const std::vector<Vec2> previous = std::move(previous_fixed_);
    previous_fixed_ = fixed_points_;
    if (has_previous_)
      CarryForward(previous, applied_.speed, applied_.yaw_rate, m.time - previous_time_, safety_.rear_axle_x(),
                   scan_points_);
    has_previous_ = true;
    previous_time_ = m.time;
  }
  if (NormSq(estimate_.pose.position - goal_) <= goal_radius_ * goal_radius_) at_goal_ = true;
  SelfState self;
  self.position = estimate_.pose.position;
  self.velocity = self_velocity_command_ ? last_command_ : estimate_.velocity;
  self.heading = estimate_.pose.heading;
  // The planner steers for the goal, or for StuckEscape's substitute while it resolves a deadlock,
  // turned right while an oncoming car or pedestrian is ahead (KeepRight).
  self.goal = at_goal_ || !stages_.stuck_escape
                  ? goal_
                  : escape_.Goal(m.time, self.position, goal_, fixed_points_, self.heading);
  if (!at_goal_ && stages_.keep_right)
    self.goal = KeepRightGoal(keep_right_, self.position, self.goal, PlannerNeighbors());
  self.at_goal = at_goal_;
  MakeLocalView(self, PlannerNeighbors(), sensing_, view);
  if (perturbation_ > 0.0 && !at_goal_) {
    // A point uniform in the disc of radius perturbation_ (radius √u scaling).
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const double radius = perturbation_ * std::sqrt(u(rng_));
    const double angle = 2.0 * M_PI * u(rng_);
    view.pref_velocity = ClampNorm(view.pref_velocity + FromPolar(radius, angle), sensing_.max_speed);
  }
}

AckermannCommand OnboardPipeline::Act(Vec2 velocity_command, double dt) {
  if (at_goal_) {
    // A car that has reached its goal parks there (zero command: the controller brakes at a_max), as
    // the 2-D world's arrived robots rest at their goals: the policy was never trained to hold a position.
    velocity_command = {};
  } else if (stages_.goal_approach) {
    if (auto manoeuvre = approach_.Compute(estimate_.pose.position, estimate_.pose.heading, goal_, goal_radius_,
                                           PlannerNeighbors()))
      velocity_command = *manoeuvre;
  }
  last_command_ = ClampNorm(velocity_command, sensing_.max_speed);
  const AckermannControllerState previous = controller_.state();
  const AckermannCommand nominal = controller_.Compute({estimate_.pose.heading}, velocity_command, dt);
  const double heading_error = WrapAngle(Angle(velocity_command) - estimate_.pose.heading);
  const AckermannCommand command =
      stages_.safety_filter ? safety_.Filter(previous, nominal, heading_error, scan_points_, moving_points_, dt) : nominal;
  // The controller's rate limits go on from what was applied.
  if (safety_.action() != SafetyAction::kPass) controller_.Applied(command.speed, command.steering);
  applied_ = command;
  return command;
}

}  // namespace swarmnav
