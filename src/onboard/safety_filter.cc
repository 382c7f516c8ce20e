#include "onboard/safety_filter.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/config.h"

namespace swarmnav {

namespace {
constexpr int kSteerSamples = 9;             // steering targets over [−δ_max, δ_max]
constexpr double kSpeedSteps[] = {-1.0, -0.5, 0.0, 0.5, 1.0};  // × a_max·dt
constexpr double kMinCandidateSpeed = 1e-3;  // slower "candidates" are the stop, handled as blocked [m/s]
constexpr double kStoppedSpeed = 0.05;       // a blocked car this slow backs off [m/s]
constexpr double kTolerance = 1e-6;          // [m]
constexpr double kSlack = 0.005;             // how far a path may dip inside the margin [m]
}  // namespace

double InsideFloor(double start, double margin) {
  const double floor = 0.5 * margin;
  if (start <= floor) return start - kTolerance;
  return std::max(start - kSlack, floor);
}

const char* SafetyActionName(SafetyAction action) {
  switch (action) {
    case SafetyAction::kPass: return "pass";
    case SafetyAction::kAdjusted: return "adjusted";
    case SafetyAction::kBraking: return "braking";
    case SafetyAction::kRecovering: return "recovering";
  }
  return "?";
}

SafetyFilter SafetyFilter::Create(const SafetyFilterParams& p, const AckermannParams& car, double rear_axle_x,
                                  const std::string& source) {
  ValidateAckermannParams(car, source);
  auto bad = [&](const char* field, const char* what) { throw InputError(source + "/" + field + " " + what); };
  if (!(p.range >= 0.0) || !std::isfinite(p.range)) bad("range", "must be >= 0 (0 turns the filter off)");
  if (!(p.margin >= 0.0) || !std::isfinite(p.margin)) bad("margin", "must be >= 0");
  if (!(p.half_length > 0.0) || !std::isfinite(p.half_length)) bad("half_length", "must be > 0");
  if (!(p.half_width > 0.0) || !std::isfinite(p.half_width)) bad("half_width", "must be > 0");
  // Below 1 ms the path check takes thousands of samples per candidate and control step.
  if (!(p.sample_time >= 1e-3 && p.sample_time <= 1.0)) bad("sample_time", "must be in [0.001, 1] s");
  if (!(p.recovery_time > 0.0) || !std::isfinite(p.recovery_time)) bad("recovery_time", "must be > 0");
  if (!(p.recovery_speed > 0.0 && p.recovery_speed <= std::min(car.max_speed, car.max_reverse_speed)))
    bad("recovery_speed", "must be in (0, min(max_speed, max_reverse_speed)]");
  if (!(p.mover_factor >= 1.0) || !std::isfinite(p.mover_factor)) bad("mover_factor", "must be >= 1");
  if (!(p.wheel_half_width >= 0.0) || !std::isfinite(p.wheel_half_width)) bad("wheel_half_width", "must be >= 0");
  if (!(p.bridge_gap >= 0.0) || !std::isfinite(p.bridge_gap)) bad("bridge_gap", "must be >= 0 (0 turns bridging off)");
  if (!(p.bridge_spacing > 0.0) || !std::isfinite(p.bridge_spacing)) bad("bridge_spacing", "must be > 0");
  if (!(p.bridge_range >= 0.0) || !std::isfinite(p.bridge_range)) bad("bridge_range", "must be >= 0");
  if (p.previous_scan != 0.0 && p.previous_scan != 1.0) bad("previous_scan", "must be 0 or 1");
  if (!std::isfinite(rear_axle_x)) bad("rear_axle_x", "must be finite");
  return SafetyFilter(p, car, rear_axle_x);
}

void SafetyFilter::Reset() {
  action_ = SafetyAction::kPass;
  recovery_left_ = 0.0;
  recovery_speed_ = 0.0;
  recovery_steering_ = 0.0;
}

void FilterPoints(const std::vector<RingReturn>& ring, const SafetyFilterParams& params, std::vector<Vec2>& points,
                  std::vector<Vec2>& moving, std::vector<Vec2>* fixed) {
  points.clear();
  moving.clear();
  if (fixed) fixed->clear();
  auto add = [&](Vec2 p, bool on_mover) {
    points.push_back(p);
    if (on_mover)
      moving.push_back(p);
    else if (fixed)
      fixed->push_back(p);
  };
  for (const RingReturn& r : ring)
    if (r.valid) add(r.point, r.moving);
  if (!(params.bridge_gap > 0.0) || !(params.bridge_spacing > 0.0) || ring.size() < 2) return;
  for (size_t i = 0; i < ring.size(); ++i) {
    const RingReturn& a = ring[i];
    const RingReturn& b = ring[(i + 1) % ring.size()];
    if (!a.valid || !b.valid) continue;
    const double gap = Norm(b.point - a.point);
    if (gap >= params.bridge_gap || std::min(Norm(a.point), Norm(b.point)) > params.bridge_range) continue;
    const int pieces = static_cast<int>(std::ceil(gap / params.bridge_spacing));
    for (int k = 1; k < pieces; ++k)
      add(a.point + (b.point - a.point) * (static_cast<double>(k) / pieces), a.moving && b.moving);
  }
}

void CarryForward(const std::vector<Vec2>& previous, double speed, double yaw_rate, double dt, double rear_axle_x,
                  std::vector<Vec2>& out) {
  Vec2 rear{rear_axle_x, 0.0};
  double theta = 0.0;
  AdvanceBicycle(rear, theta, speed, yaw_rate, dt);
  const Vec2 centre = rear + FromPolar(-rear_axle_x, theta);
  for (const Vec2& p : previous) out.push_back(Rotated(p - centre, -theta));
}

namespace {
// Signed distance from `local` (in the box's frame) to an axis-aligned box of half sizes (a, b).
double BoxClearance(Vec2 local, double a, double b) {
  const double dx = std::abs(local.x) - a;
  const double dy = std::abs(local.y) - b;
  if (dx > 0.0 || dy > 0.0) return std::hypot(std::max(dx, 0.0), std::max(dy, 0.0));
  return std::max(dx, dy);
}
}  // namespace

SafetyFilter::Footprint SafetyFilter::FootprintFor(double steering) const {
  Footprint f;
  const WheelTargets w = WheelTargetsFor(car_, 1.0, steering);
  const double x = rear_axle_x_ + car_.wheelbase;
  f.wheel[0] = {x, 0.5 * car_.front_track};
  f.wheel[1] = {x, -0.5 * car_.front_track};
  f.angle[0] = w.left_steer;
  f.angle[1] = w.right_steer;
  for (int k = 0; k < 2; ++k) {
    f.cos_back[k] = std::cos(-f.angle[k]);
    f.sin_back[k] = std::sin(-f.angle[k]);
  }
  return f;
}

namespace {
// Rotated(a, φ) with cos φ and sin φ given.
Vec2 RotatedBy(Vec2 a, double c, double s) { return {c * a.x - s * a.y, s * a.x + c * a.y}; }
}  // namespace

double SafetyFilter::Clearance(Vec2 p, const Pose& pose, const Footprint& f) const {
  const Vec2 local = RotatedBy(p - pose.centre, pose.cos_back, pose.sin_back);
  double c = BoxClearance(local, params_.half_length, params_.half_width);
  // A wheel box reaches at most its half-diagonal from its knuckle: skip it when the point is further.
  if (params_.wheel_half_width > 0.0)
    for (int k = 0; k < 2; ++k) {
      const Vec2 rel = local - f.wheel[k];
      const double bound = c + wheel_reach_;  // the wheel's clearance is at least |rel| − reach
      if (bound <= 0.0 || NormSq(rel) >= bound * bound) continue;
      c = std::min(c, BoxClearance(RotatedBy(rel, f.cos_back[k], f.sin_back[k]), car_.wheel_radius,
                                   params_.wheel_half_width));
    }
  return c;
}

SafetyFilter::Bounds SafetyFilter::BoundsFor(const std::vector<Vec2>& points, const Footprint& f) const {
  // Each return has its own bounds: the margin, or for a return already inside it InsideFloor on the way
  // and its start at the end.
  Bounds b;
  b.floor.resize(points.size());
  b.end.resize(points.size());
  for (size_t i = 0; i < points.size(); ++i) {
    const double s = Clearance(points[i], Pose({0.0, 0.0}, 0.0), f);
    const bool inside = s < params_.margin;
    b.floor[i] = inside ? InsideFloor(s, params_.margin) : params_.margin - kTolerance;
    b.end[i] = inside ? s - kTolerance : -std::numeric_limits<double>::infinity();
  }
  return b;
}

bool SafetyFilter::Safe(double v, double steering, const std::vector<Vec2>& points,
                        const std::vector<Vec2>& moving, double dt, double* contact_time) const {
  const Footprint f = FootprintFor(steering);
  return SafeFrom(BoundsFor(points, f), BoundsFor(moving, f), v, steering, points, moving, dt, contact_time);
}

bool SafetyFilter::SafeFrom(const Bounds& bounds, const Bounds& bounds_moving, double v, double steering,
                            const std::vector<Vec2>& points, const std::vector<Vec2>& moving, double dt,
                            double* contact_time) const {
  if (contact_time) *contact_time = std::numeric_limits<double>::infinity();
  if (points.empty() && moving.empty()) return true;
  const Footprint footprint = FootprintFor(steering);
  // Whether any return comes closer than `limit` (its floor on the way, its end bound at the end).
  auto closer = [&](const std::vector<Vec2>& pts, const std::vector<double>& limit, Vec2 centre, double theta) {
    if (pts.empty()) return false;
    const Pose pose(centre, theta);
    for (size_t i = 0; i < pts.size(); ++i) {
      // Skipped without computing the clearance where it cannot be below the limit: a limit of −∞, or
      // a return at least limit + reach_ (and 1 µm, far more than the rounding) from the centre.
      if (!(limit[i] > -std::numeric_limits<double>::infinity())) continue;
      const double r = limit[i] + reach_ + 1e-6;
      if (r > 0.0 && NormSq(pts[i] - pose.centre) >= r * r) continue;
      if (Clearance(pts[i], pose, footprint) < limit[i]) return true;
    }
    return false;
  };

  // Rear-axle pose in the current chassis frame; the chassis centre sits −rear_axle_x ahead of it.
  Vec2 rear{rear_axle_x_, 0.0};
  double theta = 0.0;
  const double h = params_.sample_time;
  const double brake = car_.max_accel * h;
  double speed = v;
  double t = 0.0;
  Vec2 centre;
  while (true) {
    // One sample: the command's speed over the control period (conservative when speeding up), then
    // braking at a_max.
    if (t >= dt - 1e-12) {
      if (std::abs(speed) <= brake) break;
      speed -= std::copysign(brake, speed);
    }
    AdvanceBicycle(rear, theta, speed, YawRate(car_.wheelbase, speed, steering), h);
    t += h;
    // Every return where the scan sees it; a moving return also displaced towards the car (the chassis
    // centre starts at the origin, so its relative displacement is the centre's × mover_factor).
    centre = rear + FromPolar(-rear_axle_x_, theta);
    if (closer(points, bounds.floor, centre, theta) ||
        closer(moving, bounds_moving.floor, params_.mover_factor * centre, theta)) {
      if (contact_time) *contact_time = t;
      return false;
    }
    if (t > 60.0) break;  // cannot happen with a_max > 0; a guard against a degenerate loop
  }
  if (closer(points, bounds.end, centre, theta) ||
      closer(moving, bounds_moving.end, params_.mover_factor * centre, theta)) {
    if (contact_time) *contact_time = t;
    return false;
  }
  return true;
}

AckermannCommand SafetyFilter::Filter(const AckermannControllerState& previous, const AckermannCommand& nominal,
                                      double command_heading_error, const std::vector<Vec2>& scan_points,
                                      const std::vector<Vec2>& moving_points, double dt) {
  action_ = SafetyAction::kPass;
  if (params_.range <= 0.0) return nominal;
  auto in_range = [&](const std::vector<Vec2>& all) {
    std::vector<Vec2> near;
    near.reserve(all.size());
    for (const Vec2& p : all)
      if (NormSq(p) <= params_.range * params_.range) near.push_back(p);
    return near;
  };
  const std::vector<Vec2> points = in_range(scan_points), moving = in_range(moving_points);

  // Every candidate starts from here (the wheels as they were steered last).
  const Footprint now = FootprintFor(previous.steering);
  const Bounds bounds = BoundsFor(points, now), bounds_moving = BoundsFor(moving, now);
  auto safe = [&](double v, double steering, double* contact_time = nullptr) {
    return SafeFrom(bounds, bounds_moving, v, steering, points, moving, dt, contact_time);
  };
  const double dv = car_.max_accel * dt;
  const double ds = car_.max_steer_rate * dt;
  auto ramp = [&](double target) { return previous.speed + std::clamp(target - previous.speed, -dv, dv); };
  auto steer_towards = [&](double target) {
    return std::clamp(previous.steering + std::clamp(target - previous.steering, -ds, ds), -car_.max_steer,
                      car_.max_steer);
  };

  // Backing off (step 3) continues while it is safe.
  if (recovery_left_ > 0.0) {
    const double v = ramp(recovery_speed_);
    const double steer = steer_towards(recovery_steering_);
    if (safe(v, steer)) {
      recovery_left_ -= dt;
      action_ = SafetyAction::kRecovering;
      return MakeAckermannCommand(car_, v, steer);
    }
    recovery_left_ = 0.0;
  }

  // Standing still is always allowed; so is a safe command (step 1).
  if (nominal.speed == 0.0 && previous.speed == 0.0) return nominal;
  if (safe(nominal.speed, nominal.steering)) return nominal;

  // Step 2: the closest safe reachable command in the same direction of travel.
  const double sigma = nominal.speed != 0.0 ? std::copysign(1.0, nominal.speed)
                                            : (previous.speed < 0.0 ? -1.0 : 1.0);
  const double v_limit = sigma > 0.0 ? car_.max_speed : car_.max_reverse_speed;
  std::vector<double> steers;
  for (int i = 0; i < kSteerSamples; ++i)
    steers.push_back(steer_towards(-car_.max_steer + 2.0 * car_.max_steer * i / (kSteerSamples - 1)));
  steers.push_back(steer_towards(nominal.steering));
  double best_cost = std::numeric_limits<double>::infinity();
  double best_v = 0.0, best_steer = 0.0;
  for (double k : kSpeedSteps) {
    const double v = sigma * std::clamp(sigma * (previous.speed + k * dv), 0.0, v_limit);
    if (std::abs(v) < kMinCandidateSpeed) continue;
    for (double steer : steers) {
      const double cost = std::abs(v - nominal.speed) / car_.max_speed +
                          std::abs(steer - nominal.steering) / (2.0 * car_.max_steer);
      if (cost >= best_cost) continue;
      if (safe(v, steer)) {
        best_cost = cost;
        best_v = v;
        best_steer = steer;
      }
    }
  }
  if (std::isfinite(best_cost)) {
    action_ = SafetyAction::kAdjusted;
    return MakeAckermannCommand(car_, best_v, best_steer);
  }

  // Step 3: blocked. Still rolling: brake, steering for the latest first contact; the wheels stay where
  // they are unless another steering delays the contact (on a tie, swinging them to the first candidate,
  // the opposite lock, swung the nose into the pillar or wall the car was turning away from).
  if (std::abs(previous.speed) > kStoppedSpeed) {
    const double v = previous.speed - std::copysign(std::min(dv, std::abs(previous.speed)), previous.speed);
    double latest = 0.0, steer_best = previous.steering;
    safe(v, previous.steering, &latest);
    for (double steer : steers) {
      double contact = 0.0;
      safe(v, steer, &contact);
      if (contact > latest) {
        latest = contact;
        steer_best = steer;
      }
    }
    action_ = SafetyAction::kBraking;
    return MakeAckermannCommand(car_, v, steer_best);
  }
  // Stopped: back off in the other direction with the lock that best turns the direction of travel
  // towards the command (heading change v·T·tan δ/L over the recovery).
  const double e_travel = sigma > 0.0 ? command_heading_error : WrapAngle(command_heading_error - M_PI);
  const double v_back = -sigma * params_.recovery_speed;
  double best_error = std::numeric_limits<double>::infinity();
  bool found = false;
  for (double lock : {-car_.max_steer, 0.0, car_.max_steer}) {
    const double turned = v_back * params_.recovery_time * std::tan(lock) / car_.wheelbase;
    const double error = std::abs(WrapAngle(e_travel - turned));
    if (error >= best_error) continue;
    const double v = ramp(v_back);
    const double steer = steer_towards(lock);
    if (safe(v, steer)) {
      best_error = error;
      recovery_speed_ = v_back;
      recovery_steering_ = lock;
      found = true;
    }
  }
  if (found) {
    recovery_left_ = params_.recovery_time - dt;
    action_ = SafetyAction::kRecovering;
    return MakeAckermannCommand(car_, ramp(recovery_speed_), steer_towards(recovery_steering_));
  }
  action_ = SafetyAction::kBraking;
  return MakeAckermannCommand(car_, ramp(0.0), previous.steering);
}

}  // namespace swarmnav
