// The same host in C++: RAII around MuJoCo and the C ABI, the metrics JSON read back, several seeds of
// one scene; the scene's engine plugin drives the cars inside mj_step.
//   cpp_client SCENE.xml [SEEDS]
// Runs seeds 1..SEEDS (default 3) of the scene with the ORCA brain for up to 40 s each and prints one
// line per seed; exits 0 when every car of every seed arrived, 1 otherwise, 2 on a bad scene.
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>

#include <mujoco/mujoco.h>
#include <swarmnav/swarmnav_mujoco.h>

namespace {

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
struct HandleDeleter {
  void operator()(swarmnav_handle* h) const { swarmnav_detach(h); }
};

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s SCENE.xml [SEEDS]\n", argv[0]);
    return 2;
  }
  const int seeds = argc > 2 ? std::atoi(argv[2]) : 3;
  char err[1000];
  std::unique_ptr<mjModel, ModelDeleter> m(mj_loadXML(argv[1], nullptr, err, sizeof err));
  if (!m) {
    std::fprintf(stderr, "%s: %s\n", argv[1], err);
    return 2;
  }
  bool all = true;
  for (int seed = 1; seed <= seeds; ++seed) {
    std::unique_ptr<mjData, DataDeleter> d(mj_makeData(m.get()));
    const std::string options = "planner=orca;seed=" + std::to_string(seed);
    std::unique_ptr<swarmnav_handle, HandleDeleter> h(swarmnav_attach(m.get(), d.get(), options.c_str(), err, sizeof err));
    if (!h) {
      std::fprintf(stderr, "%s\n", err);
      return 2;
    }
    const int n = swarmnav_agents(h.get());
    int arrived = 0;
    while (d->time < 40.0 && arrived < n) {
      mj_step(m.get(), d.get());
      arrived = 0;
      for (int i = 0; i < n; ++i) arrived += swarmnav_at_goal(h.get(), i);
    }
    std::printf("seed %d: %d/%d arrived at t = %.2f s: %s\n", seed, arrived, n, d->time, swarmnav_metrics_json(h.get()));
    all = all && arrived == n;
  }
  return all ? 0 : 1;
}
