// Replaying a trajectory CSV: poses interpolated in time, heading across ±π, errors.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "core/config.h"
#include "render/replay.h"
#include "render/scene_agents.h"
#include "test_util.h"

namespace swarmnav::render {
namespace {

namespace fs = std::filesystem;

TEST(Replay, InterpolatesPosesLinearly) {
  auto m = testing::LoadTestModel("red_box.xml");
  testing::DataPtr d(mj_makeData(m.get()));
  const fs::path csv = testing::FreshDir("replay") / "t.csv";
  // The box drives from (1, 0.5) to (−1, 0.5) in 1 s while its heading goes 3.0 → −3.0 rad, i.e. turns
  // by +0.2832 rad through π (wrap(−6.0) = 2π − 6 = 0.2832), not by −6 rad.
  std::ofstream(csv) << "time,agent,x,y,heading\n0,box,1,0.5,3.0\n1,box,-1,0.5,-3.0\n";
  const Replay r = Replay::FromCsv(m.get(), csv.string());
  EXPECT_EQ(r.agents(), 1);
  EXPECT_DOUBLE_EQ(r.start_time(), 0.0);
  EXPECT_DOUBLE_EQ(r.end_time(), 1.0);
  const int box = mj_name2id(m.get(), mjOBJ_BODY, "box");

  r.Apply(0.5, m.get(), d.get());
  // Halfway: x = 1 + 0.5·(−2) = 0, y = 0.5; z stays the model's 0.1.
  EXPECT_NEAR(d->xpos[3 * box + 0], 0.0, 1e-12);
  EXPECT_NEAR(d->xpos[3 * box + 1], 0.5, 1e-12);
  EXPECT_NEAR(d->xpos[3 * box + 2], 0.1, 1e-12);
  EXPECT_DOUBLE_EQ(d->time, 0.5);
  // Heading 3.0 + 0.5·0.2832 = 3.1416 ≈ π: the body's x axis (xmat column 0) points along −x.
  const double h = 3.0 + 0.5 * (2 * M_PI - 6.0);
  EXPECT_NEAR(d->xmat[9 * box + 0], std::cos(h), 1e-9);
  EXPECT_NEAR(d->xmat[9 * box + 3], std::sin(h), 1e-9);

  // Beyond the recording the last pose holds.
  r.Apply(5.0, m.get(), d.get());
  EXPECT_NEAR(d->xpos[3 * box + 0], -1.0, 1e-12);
}

TEST(Replay, MovesPedestriansAlongTheirSlides) {
  // real_circle_pedestrians.xml: ped0 starts at (0.359298916, 0.414881595); its slides ped0_x, ped0_y
  // hold the displacement from there. Recorded (0.359298916, 0.414881595) at t = 0 and (1.359298916,
  // −0.585118405) at t = 2: at t = 1 it is half-way, displaced by (0.5, −0.5).
  char err[1000] = "";
  testing::ModelPtr m(mj_loadXML((std::string(SWARMNAV_SOURCE_DIR) + "/models/scenes/real_circle_pedestrians.xml").c_str(),
                                 nullptr, err, sizeof err));
  ASSERT_NE(m, nullptr) << err;
  testing::DataPtr d(mj_makeData(m.get()));
  const fs::path csv = testing::FreshDir("replay_ped") / "t.csv";
  std::ofstream(csv) << "time,agent,x,y,heading,kind\n0,ped0,0.359298916,0.414881595,0,pedestrian\n"
                        "2,ped0,1.359298916,-0.585118405,-0.785,pedestrian\n";
  const Replay r = Replay::FromCsv(m.get(), csv.string());
  r.Apply(1.0, m.get(), d.get());
  const int jx = mj_name2id(m.get(), mjOBJ_JOINT, "ped0_x"), jy = mj_name2id(m.get(), mjOBJ_JOINT, "ped0_y");
  EXPECT_NEAR(d->qpos[m->jnt_qposadr[jx]], 0.5, 1e-9);
  EXPECT_NEAR(d->qpos[m->jnt_qposadr[jy]], -0.5, 1e-9);
  const int body = mj_name2id(m.get(), mjOBJ_BODY, "ped0");
  EXPECT_NEAR(d->xpos[3 * body + 0], 0.859298916, 1e-9);
  EXPECT_NEAR(d->xpos[3 * body + 1], -0.085118405, 1e-9);
  // A "pedestrian" row for a body without the slides is refused, naming it.
  std::ofstream(csv) << "time,agent,x,y,heading,kind\n0,car0,0,0,0,pedestrian\n";
  EXPECT_THROW(Replay::FromCsv(m.get(), csv.string()), InputError);
}

TEST(Replay, RefusesUnknownAgentsAndMissingColumns) {
  auto m = testing::LoadTestModel("red_box.xml");
  const fs::path dir = testing::FreshDir("replay_bad");
  std::ofstream(dir / "a.csv") << "time,agent,x,y,heading\n0,car5,1,0.5,0\n";
  EXPECT_THROW(Replay::FromCsv(m.get(), (dir / "a.csv").string()), InputError);
  std::ofstream(dir / "b.csv") << "time,agent,x,y\n0,box,1,0.5\n";  // no heading / yaw column
  EXPECT_THROW(Replay::FromCsv(m.get(), (dir / "b.csv").string()), InputError);
  std::ofstream(dir / "c.csv") << "time,agent,x,y,yaw\n1,box,1,0.5,0\n0,box,1,0.5,0\n";
  EXPECT_THROW(Replay::FromCsv(m.get(), (dir / "c.csv").string()), InputError);
}

TEST(SceneAgents, FreeBodiesWithoutSwarmnavKeys) {
  // red_box.xml has no swarmnav/agents: every named body on a free joint is followed, without goals.
  auto m = testing::LoadTestModel("red_box.xml");
  const auto tracks = AgentTracksFromScene(m.get(), "red_box.xml");
  ASSERT_EQ(tracks.size(), 1u);
  EXPECT_EQ(tracks[0].body, "box");
  EXPECT_FALSE(tracks[0].has_goal);
}

}  // namespace
}  // namespace swarmnav::render
