#include "render/replay.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "core/config.h"
#include "core/vec2.h"
#include "plot/csv.h"

namespace swarmnav::render {

Replay Replay::FromCsv(const mjModel* m, const std::string& path) {
  const plot::CsvTable csv = plot::CsvTable::Read(path);
  const int c_t = csv.RequireColumn("time"), c_a = csv.RequireColumn("agent");
  const int c_x = csv.RequireColumn("x"), c_y = csv.RequireColumn("y");
  const int c_h = csv.Column("heading") >= 0 ? csv.Column("heading") : csv.RequireColumn("yaw");
  const int c_kind = csv.Column("kind");
  Replay r;
  std::map<std::string, size_t> index;
  for (size_t row = 0; row < csv.rows(); ++row) {
    const std::string& name = csv.Text(row, c_a);
    auto [it, inserted] = index.try_emplace(name, r.tracks_.size());
    if (inserted && c_kind >= 0 && csv.Text(row, c_kind) == "pedestrian") {
      const int body = mj_name2id(m, mjOBJ_BODY, name.c_str());
      const int jx = mj_name2id(m, mjOBJ_JOINT, (name + "_x").c_str());
      const int jy = mj_name2id(m, mjOBJ_JOINT, (name + "_y").c_str());
      if (body < 0 || jx < 0 || jy < 0 || m->jnt_type[jx] != mjJNT_SLIDE || m->jnt_type[jy] != mjJNT_SLIDE)
        throw InputError(path + ": pedestrian '" + name + "': no body " + name + " with slide joints " + name +
                         "_x and " + name + "_y");
      Track tr{name, m->jnt_qposadr[jx], true, m->jnt_qposadr[jy], m->body_pos[3 * body], m->body_pos[3 * body + 1],
               {}, {}, {}, {}};
      r.tracks_.push_back(std::move(tr));
    } else if (inserted) {
      int body = mj_name2id(m, mjOBJ_BODY, (name + "_chassis").c_str());
      if (body < 0) body = mj_name2id(m, mjOBJ_BODY, name.c_str());
      if (body < 0) throw InputError(path + ": agent '" + name + "': no body " + name + "_chassis or " + name);
      const int j = m->body_jntadr[body];
      if (j < 0 || m->jnt_type[j] != mjJNT_FREE)
        throw InputError(path + ": agent '" + name + "': its body has no free joint to replay");
      r.tracks_.push_back({name, m->jnt_qposadr[j], false, 0, 0.0, 0.0, {}, {}, {}, {}});
    }
    Track& tr = r.tracks_[it->second];
    const double t = csv.Number(row, c_t), h = csv.Number(row, c_h);
    if (!tr.t.empty() && t < tr.t.back())
      throw InputError(path + ": agent '" + name + "': time goes backwards (" + csv.Text(row, c_t) + ")");
    tr.heading.push_back(tr.t.empty() ? h : tr.heading.back() + WrapAngle(h - tr.heading.back()));
    tr.t.push_back(t);
    tr.x.push_back(csv.Number(row, c_x));
    tr.y.push_back(csv.Number(row, c_y));
  }
  if (r.tracks_.empty()) throw InputError(path + ": no trajectory rows");
  r.t0_ = std::numeric_limits<double>::infinity();
  r.t1_ = -r.t0_;
  for (const Track& tr : r.tracks_) {
    r.t0_ = std::min(r.t0_, tr.t.front());
    r.t1_ = std::max(r.t1_, tr.t.back());
  }
  return r;
}

void Replay::Apply(double t, const mjModel* m, mjData* d) const {
  for (const Track& tr : tracks_) {
    // Linear interpolation between the samples around t (held at the ends).
    const auto hi = std::upper_bound(tr.t.begin(), tr.t.end(), t);
    size_t k1 = std::min<size_t>(hi - tr.t.begin(), tr.t.size() - 1);
    size_t k0 = k1 > 0 ? k1 - 1 : 0;
    if (t >= tr.t.back()) k0 = k1 = tr.t.size() - 1;
    const double span = tr.t[k1] - tr.t[k0];
    const double w = span > 0.0 ? std::clamp((t - tr.t[k0]) / span, 0.0, 1.0) : 0.0;
    const double x = tr.x[k0] + w * (tr.x[k1] - tr.x[k0]);
    const double y = tr.y[k0] + w * (tr.y[k1] - tr.y[k0]);
    const double h = tr.heading[k0] + w * (tr.heading[k1] - tr.heading[k0]);
    if (tr.pedestrian) {
      d->qpos[tr.qpos] = x - tr.x0;
      d->qpos[tr.qpos_y] = y - tr.y0;
      continue;
    }
    mjtNum* q = d->qpos + tr.qpos;
    q[0] = x;
    q[1] = y;
    q[2] = m->qpos0[tr.qpos + 2];
    // A rotation by h about z: (cos h/2, 0, 0, sin h/2).
    q[3] = std::cos(0.5 * h);
    q[4] = 0.0;
    q[5] = 0.0;
    q[6] = std::sin(0.5 * h);
  }
  d->time = t;
  mj_forward(m, d);
}

}  // namespace swarmnav::render
