#include <gtest/gtest.h>

#include <cmath>

#include "core/config.h"
#include "perception/clustering.h"
#include "perception/perception.h"
#include "synthetic_scan.h"

namespace swarmnav {
namespace {

using testing::Scan;
using testing::SceneDisc;
using testing::SceneWall;

constexpr double kDeg = M_PI / 180.0;

Perception Default() { return Perception::Create(PerceptionParams{}); }

// A wall y = 1, 0.2 ≤ x ≤ 4, seen at a grazing angle: 72 rays from the origin, heading 2°, so rays at
// φ = 2° + 5°k. Rays with ρ = 1/sin φ < 4 and cot φ in [0.2, 4] hit it: φ = 17°..77°, 13 returns at
// (cot φ, 1). The jump rule, |Δp| ≤ max(0.1, 2·min ρ·Δφ), breaks 17→22 (0.7958 > 0.4659), 22→27
// (0.5125 > 0.3844) and 27→32 (0.3623 > 0.3294) and joins the rest (32→37: 0.2733 ≤ 0.2900, and the
// gaps shrink faster than the limits): clusters of 1, 1, 1 and 10 returns. All lie on one line, each
// gap ≤ line_max_gap = 1, so the merge rejoins them into one cluster of 13, in ray order.
TEST(Clustering, AWallAtAGrazingAngleIsOneCluster) {
  const Pose2 sensor{{0.0, 0.0}, 2.0 * kDeg};
  const LidarScan scan = Scan(72, sensor, {}, {{{0.2, 1.0}, {4.0, 1.0}}});
  PerceptionParams split;
  split.line_tolerance = 0.0;
  const std::vector<Cluster> parts = ClusterScan(scan, sensor, split);
  ASSERT_EQ(parts.size(), 4u);
  EXPECT_EQ(parts[0].points.size(), 1u);
  EXPECT_EQ(parts[1].points.size(), 1u);
  EXPECT_EQ(parts[2].points.size(), 1u);
  EXPECT_EQ(parts[3].points.size(), 10u);
  const std::vector<Cluster> one = ClusterScan(scan, sensor, PerceptionParams{});
  ASSERT_EQ(one.size(), 1u);
  ASSERT_EQ(one[0].points.size(), 13u);
  EXPECT_NEAR(one[0].points.front().x, 1.0 / std::tan(17.0 * kDeg), 1e-9);
  EXPECT_NEAR(one[0].points.back().x, 1.0 / std::tan(77.0 * kDeg), 1e-9);
  for (const Vec2& q : one[0].points) EXPECT_NEAR(q.y, 1.0, 1e-9);
}

// The merge needs the next return on the line: the same wall from x = 2.5 on moved to y = 1.1, 0.1 m off
// the line (> line_tolerance 0.02). Ray 22° still meets the near part (at x = cot 22° = 2.475 < 2.5),
// ray 17° passes its end (x = 3.271) and hits the far part at (1.1·cot 17°, 1.1) = (3.598, 1.1), ρ = 3.762.
// The near part's 12 returns (22°..77°) merge into one cluster; the far return stays on its own.
TEST(Clustering, AnOffsetWallIsNotMergedIn) {
  const Pose2 sensor{{0.0, 0.0}, 2.0 * kDeg};
  const LidarScan scan = Scan(72, sensor, {}, {{{0.2, 1.0}, {2.5, 1.0}}, {{2.5, 1.1}, {4.0, 1.1}}});
  const std::vector<Cluster> c = ClusterScan(scan, sensor, PerceptionParams{});
  ASSERT_EQ(c.size(), 2u);
  ASSERT_EQ(c[0].points.size(), 1u);
  EXPECT_NEAR(c[0].points[0].y, 1.1, 1e-9);
  EXPECT_EQ(c[1].points.size(), 12u);
}

TEST(Perception, EmptyScanGivesNoNeighbours) {
  Perception p = Default();
  LidarScan none{RingAngles(72), std::vector<double>(72, -1.0)};
  EXPECT_TRUE(p.Update(none, Pose2{}, 0.0).empty());
  // Returns at or beyond r_max = 4 m are no returns either.
  LidarScan far{RingAngles(72), std::vector<double>(72, 4.0)};
  EXPECT_TRUE(p.Update(far, Pose2{}, 0.1).empty());
}

TEST(Perception, KasaFitIsExactOnACircle) {
  // Five points on a 40° arc of the circle centred (1, 2), radius 0.3.
  std::vector<Vec2> pts;
  for (int k = 0; k < 5; ++k) pts.push_back(Vec2{1, 2} + FromPolar(0.3, (200 + 10 * k) * kDeg));
  Disc d;
  ASSERT_TRUE(FitCircleKasa(pts, d));
  EXPECT_NEAR(d.centre.x, 1.0, 1e-9);
  EXPECT_NEAR(d.centre.y, 2.0, 1e-9);
  EXPECT_NEAR(d.radius, 0.3, 1e-9);
  // Collinear points have no circle.
  EXPECT_FALSE(FitCircleKasa({{0, 0}, {1, 0}, {2, 0}}, d));
}

// With 360 rays (Δφ = 1°) a disc of r = 0.15 at 2 m subtends 2·asin(0.15/2) = 8.6°, so 8 or 9 returns
// land on it (≥ min_fit_points = 4): the Kåsa fit through noise-free points on the circle is exact, so
// centre and radius come back to within 1 mm at any bearing, including across the scan's wrap at 0°.
TEST(Perception, FineRingRecoversDiscExactly) {
  for (double bearing : {0.0, 0.3 * kDeg, 45.0 * kDeg, 181.7 * kDeg}) {
    Perception p = Default();
    const Vec2 c = FromPolar(2.0, bearing);
    const auto& n = p.Update(Scan(360, Pose2{}, {{c, 0.15}}), Pose2{}, 0.0);
    ASSERT_EQ(n.size(), 1u) << "bearing " << bearing;
    EXPECT_NEAR(n[0].position.x, c.x, 1e-3);
    EXPECT_NEAR(n[0].position.y, c.y, 1e-3);
    EXPECT_NEAR(n[0].radius, 0.15, 1e-3);
  }
}

// With the default 72-ray ring (Δφ = 5°) the same disc at 2 m is hit by only 1 or 2 rays, so its radius
// comes from the angular extent (object_fit.h): worst case, one ray through the centre: the nearest
// return is at ρ = 2 − 0.15 = 1.85, α = 2.5°, r̂ = 1.85·sin 2.5°/(1 − sin 2.5°) = 1.85·0.04362/0.95638
// = 0.0844 (error 0.066), and the centre pushed back by r̂ lands at 1.85 + 0.0844 = 1.934 (error 0.066);
// a ray 0.7° off centre (the last one-ray position) gives ρ = 1.852, r̂ = 0.0845 and a centre error of
// |(1.9363·cos 0.7°, 1.9363·sin 0.7°) − (2, 0)| = 0.068. Two rays symmetric at ±2.5° give ρ = 1.876,
// r̂ = 1.876·sin 5°/(1 − sin 5°) = 0.179 (error 0.029), centre error 0.034. Stated tolerances: centre
// 0.075 m, radius 0.07 m, over bearings swept across one ray spacing.
TEST(Perception, CoarseRingRecoversDiscWithinResolution) {
  for (double offset = 0.0; offset < 5.0; offset += 0.25) {
    Perception p = Default();
    const Vec2 c = FromPolar(2.0, (30.0 + offset) * kDeg);
    const auto& n = p.Update(Scan(72, Pose2{}, {{c, 0.15}}), Pose2{}, 0.0);
    ASSERT_EQ(n.size(), 1u) << "offset " << offset;
    EXPECT_LE(Norm(n[0].position - c), 0.075) << "offset " << offset;
    EXPECT_NEAR(n[0].radius, 0.15, 0.07) << "offset " << offset;
  }
}

// The car's pose maps the car-frame scan into the world: a car at (1, 1) facing +y (θ = 90°) with the
// LiDAR 0.1 m ahead of its origin sits at (1, 1.1); a disc at world (1, 3) is then 1.9 m straight ahead.
TEST(Perception, UsesCarPoseAndSensorOffset) {
  PerceptionParams params;
  params.sensor_offset = {0.1, 0.0};
  Perception p = Perception::Create(params);
  const Pose2 car{{1.0, 1.0}, 0.5 * M_PI};
  const Pose2 sensor{{1.0, 1.1}, 0.5 * M_PI};
  const auto& n = p.Update(Scan(360, sensor, {{{1.0, 3.0}, 0.2}}), car, 0.0);
  ASSERT_EQ(n.size(), 1u);
  EXPECT_NEAR(n[0].position.x, 1.0, 1e-3);
  EXPECT_NEAR(n[0].position.y, 3.0, 1e-3);
  EXPECT_NEAR(n[0].radius, 0.2, 1e-3);
}

// A disc moving at (0.3, 0) m/s scanned at 10 Hz moves 0.03 m per scan. With 360 rays each centre is
// exact to < 1 mm, so the two-point initiation at the second scan already gives v within
// 2·0.001/0.1 = 0.02 m/s, and the alpha-beta filter keeps it there (noise-free constant velocity is its
// fixed point). Checked after 3 scans within 0.05 m/s. A track seen once is static (velocity unknown).
// On the fine ring the centre is exact, so from the second sighting on the track sits on the true
// centre and moves 0.03 m per scan: it leaves its first position by more than move_distance = 0.2 m
// at scan 7 (0.21 m), and is a moving (kDynamicObstacle) object from then on, before that static.
TEST(Perception, TracksVelocityOfMovingDisc) {
  Perception p = Default();
  const Vec2 start{1.5, -0.5}, v{0.3, 0.0};
  for (int k = 0; k <= 8; ++k) {
    const double t = 0.1 * k;
    const auto& n = p.Update(Scan(360, Pose2{}, {{start + v * t, 0.15}}), Pose2{}, t);
    ASSERT_EQ(n.size(), 1u);
    if (k < 7) {
      EXPECT_EQ(n[0].kind, Neighbor::Kind::kStaticObstacle) << k;
      EXPECT_EQ(n[0].velocity, Vec2{}) << k;
    } else {
      EXPECT_EQ(n[0].kind, Neighbor::Kind::kDynamicObstacle) << k;  // default: moving objects are non-reciprocal
    }
  }
  const Neighbor n = p.neighbors()[0];
  EXPECT_NEAR(n.velocity.x, 0.3, 0.05);
  EXPECT_NEAR(n.velocity.y, 0.0, 0.05);
  ASSERT_EQ(p.tracks().size(), 1u);
  EXPECT_EQ(p.tracks()[0].hits, 9);
}

// A static disc whose detected centre jitters by ±0.1 m across the ray (a coarse fit, localisation
// noise) never left the 0.2 m circle around where it was first seen: it stays a kStaticObstacle with zero
// velocity at every scan. With move_distance = 0 the second sighting's two-point velocity is
// 0.1 m / 0.1 s = 1 m/s (|z − x| = 0.1 ≤ velocity_gate 0.15), and it is reported as moving.
TEST(Perception, JitteringStaticDiscStaysStatic) {
  for (double move : {0.2, 0.0}) {
    PerceptionParams params;
    params.move_distance = move;
    Perception p = Perception::Create(params);
    bool ever_moving = false;
    for (int k = 0; k < 20; ++k) {
      const Vec2 c{2.0, k % 2 == 0 ? 0.0 : 0.1};
      const auto& n = p.Update(Scan(360, Pose2{}, {{c, 0.3}}), Pose2{}, 0.1 * k);
      ASSERT_EQ(n.size(), 1u);
      if (n[0].kind != Neighbor::Kind::kStaticObstacle) ever_moving = true;
      if (move > 0.0) {
        EXPECT_EQ(n[0].velocity, Vec2{}) << k;
      }
    }
    EXPECT_EQ(ever_moving, move == 0.0) << move;
  }
}

// The same disc on the 72-ray ring: single-scan centres are off by up to 0.068 m (see above) and the
// error changes as the disc crosses the rays, so the velocity is a filtered average. At 1.2 m the disc
// subtends 2·asin(0.15/1.2) = 14.4°, 2–3 rays. From 1 s on (scans 10..30) every filtered velocity is
// within the stated 0.1 m/s of (0, 0.3), and their mean within 0.07 m/s: the mean is about
// (x̂_30 − x̂_10)/2 s, and each end is off by ≤ 0.068 m, so by ≤ 2·0.068/2 = 0.068 m/s.
TEST(Perception, TracksVelocityOnCoarseRing) {
  Perception p = Default();
  const Vec2 start{1.2, -0.45}, v{0.0, 0.3};
  Vec2 mean;
  for (int k = 0; k <= 30; ++k) {
    const double t = 0.1 * k;
    p.Update(Scan(72, Pose2{}, {{start + v * t, 0.15}}), Pose2{}, t);
    ASSERT_EQ(p.neighbors().size(), 1u);
    if (k < 10) continue;
    const Vec2 est = p.neighbors()[0].velocity;
    EXPECT_LE(Norm(est - v), 0.1) << "scan " << k;
    mean += est / 21.0;
  }
  EXPECT_LE(Norm(mean - v), 0.07);
}

// Disc A (r = 0.15) at (1.5, 0) spans bearings ±asin(0.15/1.5) = ±5.7°; disc B (r = 0.15) at (2.2, 0.3)
// lies at bearing atan(0.3/2.2) = 7.8°, distance 2.22, half-angle asin(0.15/2.22) = 3.9°, so it spans
// 3.9°..11.6° and is partly hidden behind A. Ray 5° still hits A (range ≈ 1.54), ray 6° hits B
// (range ≈ 2.1): a jump of ≈ 0.6 m > max(0.10, 2·1.54·1°) = 0.10 m, so the returns split into two
// objects, and both arcs are exact circle points (6 returns on B), so both centres come back exactly.
TEST(Perception, SplitsTwoCloseObjects) {
  Perception p = Default();
  const auto& n = p.Update(Scan(360, Pose2{}, {{{1.5, 0.0}, 0.15}, {{2.2, 0.3}, 0.15}}), Pose2{}, 0.0);
  ASSERT_EQ(n.size(), 2u);
  const Neighbor& a = Norm(n[0].position - Vec2{1.5, 0.0}) < Norm(n[1].position - Vec2{1.5, 0.0}) ? n[0] : n[1];
  const Neighbor& b = &a == &n[0] ? n[1] : n[0];
  EXPECT_NEAR(a.position.x, 1.5, 1e-3);
  EXPECT_NEAR(a.position.y, 0.0, 1e-3);
  EXPECT_NEAR(b.position.x, 2.2, 1e-3);
  EXPECT_NEAR(b.position.y, 0.3, 1e-3);
  EXPECT_NEAR(b.radius, 0.15, 1e-3);
}

// A wall x = 1, |y| ≤ 1.05 seen from the origin with 360 rays: rays with |tan θ| ≤ 1.05, i.e. −46°..46°,
// hit it: 93 returns from y = −tan 46° = −1.03553 to 1.03553, 2.07107 m end to end (> 2·max_radius =
// 0.9 m), so it is a structure. Its polyline is covered by ceil(2.07107/0.1) + 1 = 22 discs of r = 0.1,
// spaced 2.07107/21 = 0.09862 m, each pushed back 0.1 m along its ray from the wall point at bearing θ:
// centre x = 1 + 0.1·cos θ ∈ [1 + 0.1·cos 46° = 1.06947, 1.1], |y| ≤ 1.03553 + 0.1·sin 46° = 1.10746.
// All are kStaticObstacle with zero velocity, and stay so over several scans (they are not tracked).
TEST(Perception, WallBecomesChainedStaticDiscs) {
  PerceptionParams all;
  all.max_segment_discs = 0;  // the whole chain
  Perception p = Perception::Create(all);
  const std::vector<SceneWall> wall{{{1.0, -1.05}, {1.0, 1.05}}};
  for (int k = 0; k < 3; ++k) {
    const auto& n = p.Update(Scan(360, Pose2{}, {}, wall), Pose2{}, 0.1 * k);
    ASSERT_EQ(n.size(), 22u);
    for (const Neighbor& d : n) {
      EXPECT_EQ(d.kind, Neighbor::Kind::kStaticObstacle);
      EXPECT_EQ(d.velocity, Vec2{});
      EXPECT_DOUBLE_EQ(d.radius, 0.1);
      EXPECT_GE(d.position.x, 1.06947 - 1e-5);
      EXPECT_LE(d.position.x, 1.1 + 1e-9);
      EXPECT_LE(std::abs(d.position.y), 1.10746 + 1e-5);
    }
    EXPECT_TRUE(p.tracks().empty());
  }
  // max_segment_discs = 4 keeps the 4 discs nearest the car: wall points k = 9..12 at
  // y = −1.03553 + 0.09862·k ∈ {−0.1479, −0.0493, 0.0493, 0.1479}, centres |y| ≤ 0.1479 + 0.1·sin(atan
  // 0.1479) = 0.1625.
  PerceptionParams params;
  params.max_segment_discs = 4;
  Perception q = Perception::Create(params);
  const auto& n = q.Update(Scan(360, Pose2{}, {}, wall), Pose2{}, 0.0);
  ASSERT_EQ(n.size(), 4u);
  for (const Neighbor& d : n) EXPECT_LE(std::abs(d.position.y), 0.1625 + 1e-4);
  // The default keeps 1: wall point k = 10 or 11 (y = ∓0.0493, equally near), centre
  // |y| ≤ 0.0493 + 0.1·sin(atan 0.0493) = 0.0542.
  Perception def = Default();
  const auto& one = def.Update(Scan(360, Pose2{}, {}, wall), Pose2{}, 0.0);
  ASSERT_EQ(one.size(), 1u);
  EXPECT_LE(std::abs(one[0].position.y), 0.0542 + 1e-4);
  EXPECT_EQ(one[0].kind, Neighbor::Kind::kStaticObstacle);
}

// Under kByRadius a moving track with a car-like radius (0.18 ∈ [0.14, 0.26]) is a reciprocal kRobot, a
// moving pedestrian-sized one (0.08) a kDynamicObstacle.
TEST(Perception, ClassifiesByRadiusWhenAsked) {
  PerceptionParams params;
  params.classification = NeighborClassification::kByRadius;
  Perception p = Perception::Create(params);
  const Vec2 v{0.0, 0.3};
  for (int k = 0; k < 9; ++k) {  // both have moved 0.24 m > move_distance
    const double t = 0.1 * k;
    p.Update(Scan(360, Pose2{}, {{Vec2{1.5, 0.0} + v * t, 0.18}, {Vec2{-1.5, 0.0} + v * t, 0.08}}), Pose2{}, t);
  }
  ASSERT_EQ(p.neighbors().size(), 2u);
  for (const Neighbor& n : p.neighbors()) {
    if (n.position.x > 0)
      EXPECT_EQ(n.kind, Neighbor::Kind::kRobot);
    else
      EXPECT_EQ(n.kind, Neighbor::Kind::kDynamicObstacle);
  }
}

// A track not seen coasts on its prediction for max_misses = 3 scans and is dropped at the 4th.
TEST(Perception, DropsLostTracksAfterMaxMisses) {
  Perception p = Default();
  p.Update(Scan(360, Pose2{}, {{{1.5, 0.0}, 0.15}}), Pose2{}, 0.0);
  const LidarScan empty = Scan(360, Pose2{}, {});
  for (int k = 1; k <= 3; ++k) EXPECT_EQ(p.Update(empty, Pose2{}, 0.1 * k).size(), 1u) << k;
  EXPECT_TRUE(p.Update(empty, Pose2{}, 0.4).empty());
}

// A jump of the detected centre larger than velocity_gate = 0.15 m is a change of what the cluster
// covers, not motion: a static disc seen at (1.5, 0) for 3 scans (v = 0) whose detection jumps to
// (1.5, 0.2) (innovation 0.2 m, inside the 0.4 m gate) moves the track by α·0.2 = 0.08 m and leaves
// its velocity at 0 (without the gate it would become β/dt·0.2 = 0.3 m/s).
TEST(Perception, LargeJumpsMoveTheTrackButNotItsVelocity) {
  for (double gate : {0.15, 0.0}) {
    PerceptionParams params;
    params.velocity_gate = gate;
    Perception p = Perception::Create(params);
    for (int k = 0; k < 3; ++k) p.Update(Scan(360, Pose2{}, {{{1.5, 0.0}, 0.15}}), Pose2{}, 0.1 * k);
    p.Update(Scan(360, Pose2{}, {{{1.5, 0.2}, 0.15}}), Pose2{}, 0.3);
    ASSERT_EQ(p.tracks().size(), 1u);
    EXPECT_NEAR(p.tracks()[0].position.y, 0.08, 1e-3);
    EXPECT_NEAR(p.tracks()[0].velocity.y, gate > 0.0 ? 0.0 : 0.3, 1e-3) << gate;
  }
}

TEST(Perception, CreateRefusesBadParams) {
  auto refuses = [](auto edit) {
    PerceptionParams params;
    edit(params);
    EXPECT_THROW(Perception::Create(params), InputError);
  };
  refuses([](PerceptionParams& q) { q.range_max = 0.0; });
  refuses([](PerceptionParams& q) { q.range_min = 5.0; });
  refuses([](PerceptionParams& q) { q.alpha = 0.0; });
  refuses([](PerceptionParams& q) { q.move_distance = -0.1; });
  refuses([](PerceptionParams& q) { q.beta = 2.0; });
  refuses([](PerceptionParams& q) { q.max_radius = 0.01; });
  refuses([](PerceptionParams& q) { q.min_fit_points = 2; });
  refuses([](PerceptionParams& q) { q.gate = -1.0; });
  refuses([](PerceptionParams& q) { q.velocity_gate = -0.1; });
  refuses([](PerceptionParams& q) { q.segment_radius = std::nan(""); });
  try {
    PerceptionParams params;
    params.alpha = 1.5;
    ValidatePerceptionParams(params, "scene.xml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("scene.xml"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("alpha"), std::string::npos);
  }
}

}  // namespace
}  // namespace swarmnav
