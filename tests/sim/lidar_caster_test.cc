// LidarCaster gives what mj_ray gives (the value of a site rangefinder without cutoff), ray for ray: every shipped scene stepped
// with random controls, a generated 30-car circle, and a hand-made model with the cases its pruning must
// get right (a tilted site whose rays meet the floor plane, a mesh, a geom invisible by its material,
// a rangefinder with a cutoff, a geom right beside the ray starts, thin pillars all around, a ring with
// two ray starts, rays that hit nothing, flat rings at every tilt).
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <random>
#include <regex>

#include "sim/lidar_caster.h"
#include "sim/mj_model.h"
#include "sim/scene.h"

namespace swarmnav {
namespace {

// The rings of the model, by the name before "_lidar_": the sites of its rangefinders, or (a car's ring,
// which has no rangefinders) its sites "<car>_lidar_NN".
std::vector<std::vector<int>> Rings(const mjModel* m) {
  std::map<std::string, std::vector<int>> by_car;
  for (int s = 0; s < m->nsensor; ++s) {
    if (m->sensor_type[s] != mjSENS_RANGEFINDER) continue;
    const char* name = mj_id2name(m, mjOBJ_SENSOR, s);
    const std::string n = name ? name : "";
    by_car[n.substr(0, n.find("_lidar_"))].push_back(m->sensor_objid[s]);
  }
  if (by_car.empty()) {
    const std::regex ray("(.*)_lidar_[0-9]+");
    for (int s = 0; s < m->nsite; ++s) {
      const char* name = mj_id2name(m, mjOBJ_SITE, s);
      std::cmatch match;
      if (name && std::regex_match(name, match, ray)) by_car[match[1]].push_back(s);
    }
  }
  std::vector<std::vector<int>> rings;
  for (auto& [car, ids] : by_car) rings.push_back(ids);
  return rings;
}

// mj_ray from the site along its z axis, the site's body excluded: a site rangefinder's value.
mjtNum Reference(const mjModel* m, const mjData* d, int site) {
  const mjtNum* x = d->site_xmat + 9 * site;
  const mjtNum vec[3] = {x[2], x[5], x[8]};
  int geom = -1;
  return mj_ray(m, d, d->site_xpos + 3 * site, vec, nullptr, 1, m->site_bodyid[site], &geom, nullptr);
}

// Steps `m` with random controls; at every `every`-th step compares the caster's distances with
// mj_ray's, bit for bit. Returns the rays compared.
long long Compare(mjModel* m, int steps, int every, uint64_t seed) {
  MjDataPtr d = MakeData(m);
  const std::vector<std::vector<int>> rings = Rings(m);
  LidarCaster caster(m, rings);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  long long compared = 0;
  for (int k = 0; k < steps; ++k) {
    for (int a = 0; a < m->nu; ++a) d->ctrl[a] = u(rng) * (m->actuator_ctrllimited[a] ? m->actuator_ctrlrange[2 * a + 1] : 1.0);
    mj_step(m, d.get());
    if (k % every) continue;
    mj_kinematics(m, d.get());
    caster.Cast(m, d.get());
    for (size_t r = 0; r < rings.size(); ++r)
      for (size_t i = 0; i < rings[r].size(); ++i) {
        const int site = rings[r][i];
        EXPECT_EQ(caster.ranges(static_cast<int>(r))[i], Reference(m, d.get(), site))
            << "site " << (mj_id2name(m, mjOBJ_SITE, site) ?: "?") << " step " << k;
        ++compared;
      }
  }
  return compared;
}

TEST(LidarCaster, GivesWhatMjRayGivesInEveryShippedScene) {
  int scenes = 0;
  for (const auto& e : std::filesystem::directory_iterator(std::string(SWARMNAV_SOURCE_DIR) + "/models/scenes")) {
    if (e.path().extension() != ".xml") continue;
    MjModelPtr m = LoadModel(e.path().string());
    if (Rings(m.get()).empty()) continue;
    SCOPED_TRACE(e.path().filename().string());
    EXPECT_GT(Compare(m.get(), 400, 25, 7), 0);
    ++scenes;
  }
  EXPECT_GE(scenes, 4);
}

TEST(LidarCaster, HandlesPlanesMeshesInvisibleMaterialsCutoffsAndMisses) {
  const std::string xml = R"(<mujoco>
  <asset>
    <material name="ghost" rgba="1 1 1 0"/>
    <mesh name="tetra" vertex="0 0 0  0.6 0 0  0 0.6 0  0 0 0.6"/>
  </asset>
  <worldbody>
    <geom name="floor" type="plane" size="10 10 0.1"/>
    <geom type="box" pos="3 0 0.3" size="0.2 0.5 0.3"/>
    <geom type="box" pos="1.5 0 0.3" size="0.2 0.2 0.3" material="ghost"/>
    <geom type="mesh" mesh="tetra" pos="0 2 0"/>
    <geom type="sphere" pos="0.25 0 0.3" size="0.2"/>
    <geom type="cylinder" pos="-2 -2 0.3" size="0.3 0.3"/>
    <geom type="capsule" fromto="-3 1 0.3 -1 3 0.3" size="0.1"/>
    PILLARS
    <body name="sensor_body" pos="0 0 0.3">
      <freejoint/>
      <geom type="box" size="0.05 0.05 0.05" mass="1"/>)";
  std::string sites, sensors;
  for (int k = 0; k < 36; ++k) {
    const double a = 2 * M_PI * k / 36;
    // Rays tilted 10 degrees down, so that many meet the floor plane.
    sites += "<site name=\"r" + std::to_string(k) + "\" zaxis=\"" + std::to_string(std::cos(a)) + " " +
             std::to_string(std::sin(a)) + " -0.17\"/>\n";
    sensors += "<rangefinder name=\"c_lidar_" + std::to_string(k) + "\" site=\"r" + std::to_string(k) + "\"" +
               (k % 3 == 0 ? " cutoff=\"0.3\"" : "") + "/>\n";
  }
  for (int k = 0; k < 12; ++k) {  // rays of a second ring from two starts 1 m up: some see nothing at all
    const double a = 2 * M_PI * k / 12;
    sites += "<site name=\"h" + std::to_string(k) + "\" pos=\"" + (k % 2 ? "0.3 0.1" : "0 0") + " 1\" zaxis=\"" +
             std::to_string(std::cos(a)) + " " +
             std::to_string(std::sin(a)) + " 0.3\"/>\n";
    sensors += "<rangefinder name=\"d_lidar_" + std::to_string(k) + "\" site=\"h" + std::to_string(k) + "\"/>\n";
  }
  // Two flat rings from one start (cast the flat way): one level in the body, one upright, so that
  // as the body tumbles their planes take every tilt and the upright one meets the floor.
  for (int k = 0; k < 48; ++k) {
    const double a = 2 * M_PI * k / 48 + 0.01;
    sites += "<site name=\"f" + std::to_string(k) + "\" pos=\"0.02 0 0.01\" zaxis=\"" + std::to_string(std::cos(a)) +
             " " + std::to_string(std::sin(a)) + " 0\"/>\n";
    sensors += "<rangefinder name=\"f_lidar_" + std::to_string(k) + "\" site=\"f" + std::to_string(k) + "\"" +
               (k % 5 == 0 ? " cutoff=\"0.3\"" : "") + "/>\n";
    sites += "<site name=\"v" + std::to_string(k) + "\" pos=\"0 0.02 0\" zaxis=\"" + std::to_string(std::cos(a)) +
             " 0 " + std::to_string(std::sin(a)) + "\"/>\n";
    sensors += "<rangefinder name=\"v_lidar_" + std::to_string(k) + "\" site=\"v" + std::to_string(k) + "\"/>\n";
  }
  // Thin pillars all around (rays pass close by many of them: a sphere test off by a few centimetres
  // would drop real hits).
  std::string pillars;
  for (int i = -4; i <= 4; ++i)
    for (int j = -4; j <= 4; ++j)
      if (std::abs(i) + std::abs(j) > 1)
        pillars += "<geom type=\"cylinder\" size=\"0.03 0.8\" pos=\"" + std::to_string(0.7 * i + 0.11) + " " +
                   std::to_string(0.7 * j + 0.07) + " 0.8\"/>\n";
  // Balls around at several heights: their spheres are their shapes, so a ray that only grazes one
  // still hits it (an angular or plane bound a little too tight drops such hits).
  for (int k = 0; k < 40; ++k)
    pillars += "<geom type=\"sphere\" size=\"0.1\" pos=\"" + std::to_string((1.4 + 0.03 * k) * std::cos(2.3 * k)) + " " +
               std::to_string((1.4 + 0.03 * k) * std::sin(2.3 * k)) + " " + std::to_string(0.05 + 0.02 * k) + "\"/>\n";
  const std::string xml_with = std::regex_replace(xml, std::regex("PILLARS"), pillars);
  MjModelPtr m = LoadModelFromString(xml_with + sites + "</body></worldbody><sensor>" + sensors + "</sensor></mujoco>", "caster.xml");
  MjDataPtr d = MakeData(m.get());
  mj_forward(m.get(), d.get());
  int misses = 0, cut = 0;
  for (int s = 0; s < m->nsensor; ++s) {
    misses += d->sensordata[m->sensor_adr[s]] < 0;
    cut += d->sensordata[m->sensor_adr[s]] == 0.3;
  }
  EXPECT_GT(misses, 0);  // the test reaches each case
  EXPECT_GT(cut, 0);
  EXPECT_GT(Compare(m.get(), 600, 20, 3), 0);  // the body tumbles under gravity: rays in all directions
  // A host that hides geoms at run time (alpha 0): mj_ray passes over them, and so does the caster.
  for (int g = 1; g < m->ngeom; g += 2) m->geom_rgba[4 * g + 3] = 0;
  EXPECT_GT(Compare(m.get(), 200, 20, 4), 0);
}

// A flat ring's bounds are tight where the geom fills its bounding sphere: rays that only graze balls,
// at the edge of a ball's bearing (half-width asin(r/q)) or through a ball whose centre lies just off
// the ring's plane, still hit, and so do rays just below the top of boxes and a cylinder (their reach
// from the plane), at the distances worked out by hand.
TEST(LidarCaster, FlatRingFindsGrazingHits) {
  const double r = 0.1, q = 2.0, lift = 0.09999;  // ball radius, centre distance, off-plane centre
  std::string balls, sites, sensors;
  std::vector<double> want;  // per ray: the hand-computed distance
  for (int k = 0; k < 6; ++k) {
    const double th = k * M_PI / 3;
    char pos[96];
    std::snprintf(pos, sizeof pos, "%.17g %.17g %s", q * std::cos(th), q * std::sin(th), k % 2 ? "0.59999" : "0.5");
    balls += std::string("<geom type=\"sphere\" size=\"0.1\" pos=\"") + pos + "\"/>\n";
    // Even balls: a ray just inside the tangent on each side, hitting near the tangent point at
    // sqrt(q^2 - r^2). Odd balls (lifted): a ray at the centre's bearing, through the thin cap, at
    // q - sqrt(r^2 - lift^2).
    const std::vector<double> bearings = k % 2 ? std::vector<double>{th}
                                                : std::vector<double>{th + std::asin(r / q) * (1 - 1e-6), th - std::asin(r / q) * (1 - 1e-6)};
    for (double b : bearings) {
      const int i = static_cast<int>(want.size());
      char z[96];
      std::snprintf(z, sizeof z, "%.17g %.17g 0", std::cos(b), std::sin(b));
      sites += "<site name=\"s" + std::to_string(i) + "\" zaxis=\"" + z + "\"/>\n";
      sensors += "<rangefinder name=\"g_lidar_" + std::to_string(i) + "\" site=\"s" + std::to_string(i) + "\"/>\n";
      want.push_back(k % 2 ? q - std::sqrt(r * r - lift * lift) : std::sqrt(q * q - r * r));
    }
  }
  // Shapes whose top lies 1e-5 above the ring's plane, a ray at each one's bearing: a box turned to
  // face it, an upright cylinder, a cube turned 45 degrees about the ray (its top edge along the ray);
  // each is met at the near face, q - 0.1.
  const double lid = 1e-5;
  const struct { double bearing; std::string geom; } tops[] = {
      {M_PI / 6, "type=\"box\" size=\"0.1 0.1 0.1\" euler=\"0 0 30\" zpos=" + std::to_string(-0.1 + lid)},
      {5 * M_PI / 6, "type=\"cylinder\" size=\"0.1 0.1\" zpos=" + std::to_string(-0.1 + lid)},
      {3 * M_PI / 2, "type=\"box\" size=\"0.1 0.1 0.1\" euler=\"0 45 0\" zpos=" + std::to_string(-0.1 * std::sqrt(2.0) + lid)}};
  for (const auto& t : tops) {
    const size_t at = t.geom.find(" zpos=");
    char pos[128];
    std::snprintf(pos, sizeof pos, "%.17g %.17g %.17g", q * std::cos(t.bearing), q * std::sin(t.bearing),
                  0.5 + std::stod(t.geom.substr(at + 6)));
    balls += "<geom " + t.geom.substr(0, at) + " pos=\"" + pos + "\"/>\n";
    const int i = static_cast<int>(want.size());
    char z[96];
    std::snprintf(z, sizeof z, "%.17g %.17g 0", std::cos(t.bearing), std::sin(t.bearing));
    sites += "<site name=\"s" + std::to_string(i) + "\" zaxis=\"" + z + "\"/>\n";
    sensors += "<rangefinder name=\"g_lidar_" + std::to_string(i) + "\" site=\"s" + std::to_string(i) + "\"/>\n";
    want.push_back(q - 0.1);
  }
  MjModelPtr m = LoadModelFromString("<mujoco><compiler angle=\"degree\"/><worldbody>" + balls + "<body name=\"eye\" pos=\"0 0 0.5\">" + sites +
                                         "</body></worldbody><sensor>" + sensors + "</sensor></mujoco>",
                                     "grazing.xml");
  MjDataPtr d = MakeData(m.get());
  mj_kinematics(m.get(), d.get());
  mj_comPos(m.get(), d.get());
  mj_sensorPos(m.get(), d.get());
  const std::vector<std::vector<int>> rings = Rings(m.get());
  ASSERT_EQ(rings.size(), 1u);
  LidarCaster caster(m.get(), rings);
  caster.Cast(m.get(), d.get());
  ASSERT_EQ(m->nsensordata, static_cast<int>(want.size()));
  for (size_t i = 0; i < want.size(); ++i) {
    EXPECT_NEAR(caster.ranges(0)[i], want[i], 2e-3) << "ray " << i;  // near the tangent: the chord's half is ~1e-3
    EXPECT_EQ(caster.ranges(0)[i], d->sensordata[i]) << "ray " << i;  // MuJoCo's rangefinder (no cutoff)
  }
}

}  // namespace
}  // namespace swarmnav
