// The clear-error loader, MuJoCo's error handler, the stepping monitor and the URDF reader's messages.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <sstream>

#include "core/config.h"
#include "sim/car_spec.h"
#include "sim/custom_section.h"
#include "sim/mj_model.h"
#include "sim/scene_config.h"
#include "sim/step_check.h"

namespace swarmnav {
namespace {

const std::string kData = std::string(SWARMNAV_SOURCE_DIR) + "/tests/sim/data/";

// The InputError message of LoadModel(path), or "" when it loads.
std::string LoadError(const std::string& path) {
  try {
    LoadModel(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Loader, BrokenFilesNameTheFileAndMujocosReason) {
  struct Case {
    const char* file;
    const char* reason;  // a fragment of MuJoCo's own message
  };
  for (const Case& c : {Case{"unknown_element.xml", "unrecognized element"},
                        Case{"malformed.xml", "XML_ERROR_MISMATCHED_ELEMENT"},
                        Case{"bad_number.xml", "bad format in attribute 'size'"},
                        Case{"missing_joint.xml", "unknown transmission target 'no_such_joint'"}}) {
    const std::string path = kData + c.file;
    const std::string msg = LoadError(path);
    SCOPED_TRACE(path);
    EXPECT_EQ(msg.rfind(path + ": MuJoCo could not load the model: ", 0), 0u) << msg;
    EXPECT_NE(msg.find(c.reason), std::string::npos) << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << "message should be one line: " << msg;
  }
}

TEST(Loader, MissingFileIsAnInputError) {
  const std::string path = kData + "does_not_exist.xml";
  EXPECT_EQ(LoadError(path), path + ": no such model file");
}

TEST(Loader, StringLoaderNamesTheGivenName) {
  try {
    LoadModelFromString("<mujoco><worldbody><geom type=\"sphere\"/></worldbody></mujoco>", "inline.xml");
    FAIL() << "a sphere without size must not compile";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("inline.xml: MuJoCo could not load the model: ", 0), 0u) << e.what();
  }
  auto m = LoadModelFromString("<mujoco><worldbody><geom type=\"sphere\" size=\"0.1\"/></worldbody></mujoco>", "ok");
  EXPECT_EQ(m->ngeom, 1);
}

TEST(Loader, MujocoFatalErrorsBecomeExceptions) {
  InstallMujocoErrorHandlers();
  // MuJoCo's default handler prints and waits for Enter; ours throws.
  EXPECT_THROW(mju_error("test error"), MujocoError);
}

TEST(Urdf, BrokenUrdfsNameTheFileAndWhatIsMissing) {
  try {
    CarSpecFromUrdf(kData + "missing_wheel.urdf");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), kData + "missing_wheel.urdf: link 'steer_fl_link' is missing");
  }
  try {
    CarSpecFromUrdf(kData + "not_xml.urdf");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(kData + "not_xml.urdf: ", 0), 0u) << e.what();
  }
  // urdfdom drops an element it cannot parse and goes on: its own first error is the message.
  try {
    CarSpecFromUrdf(kData + "nan_mass.urdf");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), kData + "nan_mass.urdf: Inertial: mass [nan] is not a float");
  }
  EXPECT_THROW(CarSpecFromUrdf(kData + "none.urdf"), InputError);
}

// A box falling onto the floor: healthy stepping, then injected faults.
std::string BoxXml(int nconmax) {
  return "<mujoco><size nconmax=\"" + std::to_string(nconmax) +
         "\" njmax=\"200\"/><worldbody><geom name=\"floor\" type=\"plane\" size=\"1 1 .1\"/>"
         "<body pos=\"0 0 0.2\"><freejoint/><geom type=\"box\" size=\".1 .1 .1\"/></body>"
         "<body pos=\"0.5 0 0.2\"><freejoint/><geom type=\"box\" size=\".1 .1 .1\"/></body></worldbody></mujoco>";
}

TEST(StepMonitor, HealthyStepsReportNothing) {
  auto m = LoadModelFromString(BoxXml(20), "box");
  auto d = MakeData(m.get());
  StepMonitor mon;
  mon.Reset(d.get());
  for (int i = 0; i < 500; ++i) {
    mj_step(m.get(), d.get());
    ASSERT_EQ(mon.Check(m.get(), d.get()), "") << "step " << i;
  }
}

TEST(StepMonitor, ArenaOverflowIsReported) {
  // MuJoCo 3 keeps contacts and constraints in the arena (<size memory>; nconmax is a legacy hint):
  // four resting boxes make 16 box-plane contacts, whose constraints do not fit in 24 KB. MuJoCo drops
  // them with mjWARN_CNSTRFULL and the boxes fall through the floor.
  std::string boxes;
  for (int i = 0; i < 4; ++i)
    boxes += "<body pos=\"" + std::to_string(0.5 * i) + " 0 0.2\"><freejoint/><geom type=\"box\" size=\".1 .1 .1\"/></body>";
  auto m = LoadModelFromString("<mujoco><size memory=\"24K\"/><worldbody><geom name=\"floor\" type=\"plane\" size=\"5 5 .1\"/>" +
                                   boxes + "</worldbody></mujoco>",
                               "boxes");
  CheckOptions opt;
  opt.seconds = 0.5;
  const CheckReport r = CheckModel(m.get(), opt, "boxes");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.problems[0].find("constraint buffer full"), std::string::npos) << r.problems[0];
}

TEST(StepMonitor, NanStateAndTimeResetAreReported) {
  auto m = LoadModelFromString(BoxXml(20), "box");
  auto d = MakeData(m.get());
  StepMonitor mon;
  for (int i = 0; i < 10; ++i) mj_step(m.get(), d.get());
  mon.Reset(d.get());
  d->qpos[0] = std::numeric_limits<double>::quiet_NaN();
  mj_step(m.get(), d.get());  // MuJoCo warns (bad qpos), resets the state to qpos0 and t = 0
  const std::string msg = mon.Check(m.get(), d.get());
  EXPECT_NE(msg.find("bad qpos"), std::string::npos) << msg;
  EXPECT_NE(msg.find("time did not advance"), std::string::npos) << msg;
  EXPECT_NE(msg.find("[MuJoCo: "), std::string::npos) << "MuJoCo's own text is kept: " << msg;
}

TEST(SceneConfig, MissingKeysAreNamed) {
  // Only the cars and their goals are required; everything else has the key table's default.
  auto m = LoadModelFromString(
      "<mujoco><custom><text name=\"swarmnav/layout\" data=\"circle\"/></custom></mujoco>", "partial.xml");
  try {
    SceneConfig::FromModel(m.get(), "partial.xml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "partial.xml: <custom> has no <text name=\"swarmnav/agents\"> listing them");
  }
  auto m2 = LoadModelFromString(
      "<mujoco><custom><text name=\"swarmnav/agents\" data=\"car0\"/>"
      "<numeric name=\"swarmnav/goal/car0\" data=\"1 2 3\"/></custom></mujoco>",
      "goal.xml");
  try {
    SceneConfig::FromModel(m2.get(), "goal.xml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "goal.xml: <custom> key \"swarmnav/goal/car0\" must hold 2 value(s), has 3");
  }
}

}  // namespace
}  // namespace swarmnav
