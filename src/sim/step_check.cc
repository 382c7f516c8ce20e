#include "sim/step_check.h"

#include <cmath>
#include <cstdint>
#include <cstdio>

#include "core/config.h"
#include "sim/car_names.h"
#include "keys/scene_settings.h"
#include "sim/custom_section.h"
#include "sim/mj_model.h"
#include "sim/pedestrian_driver.h"

namespace swarmnav {

std::string WarningName(int w) {
  switch (w) {
    case mjWARN_INERTIA: return "(near) singular inertia matrix";
    case mjWARN_CONTACTFULL: return "contact buffer full (raise <size memory>, or <size nconmax>)";
    case mjWARN_CNSTRFULL: return "constraint buffer full (raise <size memory>, or <size njmax>)";
    case mjWARN_BADQPOS: return "bad qpos (NaN/inf, state reset)";
    case mjWARN_BADQVEL: return "bad qvel (NaN/inf, state reset)";
    case mjWARN_BADQACC: return "bad qacc (NaN/inf, state reset)";
    case mjWARN_BADCTRL: return "bad ctrl (NaN/inf)";
    default: return "warning " + std::to_string(w);
  }
}

void StepMonitor::Reset(const mjData* d) {
  for (int w = 0; w < mjNWARNING; ++w) last_count_[w] = d->warning[w].number;
  last_time_ = d->time;
}

std::string StepMonitor::Check(const mjModel* m, const mjData* d) {
  std::string msg;
  auto add = [&](const std::string& s) { msg += (msg.empty() ? "" : "; ") + s; };
  for (int w = 0; w < mjNWARNING; ++w) {
    if (d->warning[w].number != last_count_[w]) add(WarningName(w));
    last_count_[w] = d->warning[w].number;
  }
  for (int i = 0; i < m->nq; ++i)
    if (!std::isfinite(d->qpos[i])) { add("NaN in qpos"); break; }
  for (int i = 0; i < m->nv; ++i)
    if (!std::isfinite(d->qvel[i])) { add("NaN in qvel"); break; }
  if (!(d->time > last_time_)) add("time did not advance (state reset by MuJoCo)");
  const std::string text = TakeMujocoWarningText();
  if (!msg.empty() && !text.empty()) msg += " [MuJoCo: " + text + "]";
  last_time_ = d->time;
  return msg;
}

CheckReport CheckModel(mjModel* m, const CheckOptions& opt, const std::string& source) {
  CheckReport rep;
  rep.nconmax = m->nconmax;
  rep.njmax = m->njmax;
  MjDataPtr d = MakeData(m);
  const CustomKeys keys = ReadCustomKeys(m, source);
  const KeyReader r(keys);
  std::vector<PedestrianDriver> peds;
  if (opt.drive) peds = PedestrianDriversFromModel(m, r);
  for (size_t i = 0; i < peds.size(); ++i) peds[i].Reset(opt.seed * 1000003ULL + i);
  std::vector<int> drive;
  if (opt.drive && IsSwarmnavScene(keys)) {
    const double wheel_radius = r.RequireNumber(KeyOf(&SceneSettings::car, &AckermannParams::wheel_radius).name);
    for (const std::string& a : r.Names(AgentsKey().name)) {
      const CarNames n{a};
      for (const std::string& act : {n.ActDriveRL(), n.ActDriveRR()}) {
        const int id = mj_name2id(m, mjOBJ_ACTUATOR, act.c_str());
        if (id < 0) throw InputError(source + ": actuator '" + act + "' of agent '" + a + "' is missing");
        drive.push_back(id);
      }
    }
    for (int id : drive) d->ctrl[id] = opt.drive_speed / wheel_radius;
  }
  StepMonitor monitor;
  monitor.Reset(d.get());
  const int steps = static_cast<int>(std::ceil(opt.seconds / m->opt.timestep - 1e-9));
  const int sensor_every = std::max(1, static_cast<int>(std::lround(1.0 / (opt.sensor_rate * m->opt.timestep))));
  const int saved_flags = m->opt.disableflags;
  for (int i = 0; i < steps; ++i) {
    for (PedestrianDriver& p : peds) p.Compute(m, d.get());
    m->opt.disableflags = i % sensor_every == 0 ? saved_flags & ~mjDSBL_SENSOR : saved_flags | mjDSBL_SENSOR;
    const double t = d->time;
    mj_step(m, d.get());
    rep.max_ncon = std::max(rep.max_ncon, d->ncon);
    rep.max_nefc = std::max(rep.max_nefc, d->nefc);
    const std::string problem = monitor.Check(m, d.get());
    if (!problem.empty()) {
      if (rep.problems.size() < 5) {
        char buf[64];
        std::snprintf(buf, sizeof(buf), "t=%.3f s: ", t);
        rep.problems.push_back(buf + problem);
      }
      ++rep.problem_count;
    }
    ++rep.steps;
  }
  m->opt.disableflags = saved_flags;
  rep.sim_time = d->time;
  return rep;
}

}  // namespace swarmnav
