// swarmnav._swarmnav: the C++ behind the Python package (python/swarmnav). Numpy arrays in and out; the
// GIL is released while the world steps. Bad arguments raise ValueError with SwarmNav's message.
#include <nanobind/nanobind.h>
#include <nanobind/ndarray.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "core/config.h"
#include "core/data_path.h"
#include "policy/checkpoint.h"
#include "policy/fast_policy.h"
#include "policy/parallel_env.h"
#include "policy/policy_config.h"
#ifdef SWARMNAV_PYTHON_MUJOCO
#include "plugin/engine_plugin.h"
#include "plugin/mujoco_host.h"
#include "plugin/mujoco_vec_env.h"
#include "plugin/policy_factory.h"
#include "render/renderer.h"
#endif

namespace nb = nanobind;
using namespace nb::literals;

namespace swarmnav {
namespace {

using FloatArray = nb::ndarray<nb::numpy, float>;

// A NumPy copy of `v`: rows x cols, or 1-D when cols is 0.
template <typename T>
nb::ndarray<nb::numpy, T> ToNumpy(const std::vector<T>& v, size_t rows = 0, size_t cols = 0) {
  auto* data = new std::vector<T>(v);  // owned by the array
  nb::capsule owner(data, [](void* p) noexcept { delete static_cast<std::vector<T>*>(p); });
  const size_t shape[2] = {cols == 0 ? v.size() : rows, cols};
  return nb::ndarray<nb::numpy, T>(data->data(), cols == 0 ? 1 : 2, shape, owner);
}

// The (rows x 2) action array a step takes, checked: its shape and finite values.
using ActionArray = nb::ndarray<const float, nb::ndim<2>, nb::c_contig, nb::device::cpu>;
std::span<const float> CheckedActions(const ActionArray& actions, int rows) {
  if (static_cast<int>(actions.shape(0)) != rows || actions.shape(1) != 2)
    throw InputError("actions: expected shape (" + std::to_string(rows) + ", 2)");
  for (size_t k = 0; k < actions.size(); ++k)
    if (!std::isfinite(actions.data()[k])) throw InputError("actions: not finite");
  return std::span<const float>(actions.data(), actions.size());
}

// The environment spec from the Python arguments (swarmnav eval's options).
ParallelEnvSpec MakeSpec(const std::string& layout, double map_size, int robots, int obstacles, int static_obstacles,
                         double start_jitter, const std::string& config, double action_clip) {
  ParallelEnvSpec spec;
  spec.scenario.layout = layout;
  spec.scenario.map_size = map_size;
  spec.scenario.robots = robots;
  spec.scenario.dynamic_obstacles = obstacles;
  spec.scenario.static_obstacles = static_obstacles;
  spec.scenario.start_jitter = start_jitter;
  spec.config = LoadConfig(ResolveDataPath(config));
  spec.action_clip = action_clip;
  return spec;
}

// A policy checkpoint run torch-free (the project's Eigen forward pass), as `swarmnav eval` runs it.
class Policy {
 public:
  explicit Policy(const std::string& path) : path_(ResolveDataPath(path)) {
    CheckpointMeta meta = ReadSidecar(path_);
    policy_ = std::make_unique<FastPolicy>(LoadPolicyWeights(path_, &meta));
    obs_dim_ = policy_->weights().obs_dim();
    method_ = meta.method;
  }
  // The mean action (the deterministic policy) of each row of obs [n, obs_dim].
  FloatArray Mean(nb::ndarray<const float, nb::ndim<2>, nb::c_contig, nb::device::cpu> obs) {
    if (static_cast<int>(obs.shape(1)) != obs_dim_)
      throw InputError("obs: expected rows of " + std::to_string(obs_dim_) + " values, got " + std::to_string(obs.shape(1)));
    const int n = static_cast<int>(obs.shape(0));
    std::vector<float> out(static_cast<size_t>(n) * 2, 0.0f);
    // Copied as PolicyPlanner holds its batch (a std::vector): the forward pass then runs on memory laid
    // out as the C++ planner's, and gives its actions bit for bit.
    std::vector<float> in(obs.data(), obs.data() + static_cast<size_t>(n) * obs_dim_);
    if (n > 0) {
      nb::gil_scoped_release release;
      policy_->Mean(in, n, out);
    }
    return ToNumpy(out, n, 2);
  }
  int obs_dim() const { return obs_dim_; }
  const std::string& path() const { return path_; }
  const std::string& method() const { return method_; }

 private:
  std::string path_, method_;
  std::unique_ptr<FastPolicy> policy_;
  int obs_dim_ = 0;
};

#ifdef SWARMNAV_PYTHON_MUJOCO
// One MuJoCo scene as a multi-agent environment: the trainer's MuJoCo back-end (plugin/mujoco_vec_env.h)
// with one world and one episode per reset. Every car an agent: its observation is the policy's, built
// from the plugin's LiDAR perception; its action (Δv, eq. 6) drives the car through the onboard pipeline
// and the Ackermann controller; one step is one control period.
class MujocoScene {
 public:
  MujocoScene(const std::string& scene, const std::string& options, const std::string& config)
      : scene_(scene), options_(options) {
    pc_ = LoadPolicyConfig(ResolveDataPath(config));
    if (pc_.stages.empty()) throw InputError(config + ": no stages");
    stage_ = pc_.stages.front();
    stage_.backend = "mujoco";
    stage_.scenes = {scene};
    stage_.scene_options = options;
    stage_.friction_min = stage_.friction_max = stage_.mass_min = stage_.mass_max = 1.0;
    Reset(0);
  }
  void Reset(uint64_t seed) {
    renderer_.reset();  // drawn the old world's model
    env_ = std::make_unique<MujocoVecEnv>(pc_, stage_, EnvRequest{1, seed, 1, 1});
    rewards_.assign(env_->slots(), 0.0f);
    dones_.assign(env_->slots(), 0);
  }
  void Step(std::span<const float> actions) { env_->Step(actions, rewards_, dones_); }
  int slots() const { return env_->slots(); }
  int obs_dim() const { return env_->obs_dim(); }
  const MujocoVecEnv& env() const { return *env_; }
  const std::vector<float>& rewards() const { return rewards_; }
  const std::vector<uint8_t>& dones() const { return dones_; }
  // Per car: 1 when it has touched anything but the ground in this episode, 1 when its chassis is within
  // the goal radius of its goal.
  std::vector<uint8_t> Collided() const {
    const std::vector<char>& c = env_->host(0).collided();
    return std::vector<uint8_t>(c.begin(), c.end());
  }
  std::vector<uint8_t> AtGoal() const {
    const MujocoHost& h = env_->host(0);
    std::vector<uint8_t> out;
    for (int i = 0; i < h.brain().size(); ++i)
      out.push_back(Norm(h.TruePose(i).position - h.config().agents[i].goal) <= h.config().goal_radius);
    return out;
  }
  std::vector<std::string> Names() const {
    std::vector<std::string> out;
    for (const AgentConfig& a : env_->host(0).config().agents) out.push_back(a.name);
    return out;
  }
  double Time() const { return env_->host(0).time(); }
  // An RGB frame (height x width x 3) of the scene now, drawn headless (OSMesa) from `camera` (swarmnav
  // render's --camera: "top", "track:car0", an MJCF camera's name).
  const render::Frame& Render(int width, int height, const std::string& camera) {
    if (!renderer_ || width != width_ || height != height_ || camera != camera_) {
      render::RenderOptions o;
      o.width = width;
      o.height = height;
      o.camera = render::ParseCameraSpec(camera);
      renderer_.reset();
      renderer_ = render::Renderer::Create(env_->model(0), o);
      width_ = width, height_ = height, camera_ = camera;
    }
    return renderer_->Render(env_->data(0));
  }

 private:
  std::string scene_, options_;
  PolicyConfig pc_;
  StageParams stage_;
  std::unique_ptr<MujocoVecEnv> env_;
  std::unique_ptr<render::Renderer> renderer_;  // made by the first Render (its model: the env's world 0)
  int width_ = 0, height_ = 0;
  std::string camera_;
  std::vector<float> rewards_;
  std::vector<uint8_t> dones_;
};
#endif

// The bindings, one class each (NB_MODULE below lists them).
void BindWorld2D(nb::module_& m) {
  nb::class_<ParallelWorldEnv>(m, "World2D",
                               "One 2-D world: every robot an agent (observation eq. 4, action Δv of eq. 6, reward eq. 15).")
      .def("__init__",
           [](ParallelWorldEnv* self, const std::string& layout, double map_size, int robots, int obstacles,
              int static_obstacles, double start_jitter, const std::string& config, double action_clip, bool use_ap) {
             ParallelEnvSpec spec =
                 MakeSpec(layout, map_size, robots, obstacles, static_obstacles, start_jitter, config, action_clip);
             spec.use_ap = use_ap;
             new (self) ParallelWorldEnv(std::move(spec));
           },
           "layout"_a = "circle", "map_size"_a = 10.0, "robots"_a = 10, "obstacles"_a = 0, "static_obstacles"_a = 0,
           "start_jitter"_a = 0.0, "config"_a = "models/configs/swarmnav.yaml", "action_clip"_a = 1.5, "use_ap"_a = true)
      .def("reset", &ParallelWorldEnv::Reset, "seed"_a, "A new episode: trial 0 of `swarmnav eval --seed seed`.")
      .def(
          "step",
          [](ParallelWorldEnv& e, const ActionArray& actions) {
            const std::span<const float> a = CheckedActions(actions, e.robots());
            nb::gil_scoped_release release;
            e.Step(a);
          },
          "actions"_a, "One control step; row i is robot i's Δv (eq. 6).")
      .def_prop_ro("robots", &ParallelWorldEnv::robots)
      .def_prop_ro("obs_dim", &ParallelWorldEnv::obs_dim)
      .def_prop_ro("obs", [](const ParallelWorldEnv& e) { return ToNumpy(e.obs(), e.robots(), e.obs_dim()); }, nb::rv_policy::move)
      .def_prop_ro("last_obs", [](const ParallelWorldEnv& e) { return ToNumpy(e.last_obs(), e.robots(), e.obs_dim()); },
                   nb::rv_policy::move)
      .def_prop_ro("active", [](const ParallelWorldEnv& e) { return ToNumpy(e.active()); }, nb::rv_policy::move)
      .def_prop_ro("rewards", [](const ParallelWorldEnv& e) { return ToNumpy(e.rewards(), e.robots(), 1); }, nb::rv_policy::move)
      .def_prop_ro("terminated", [](const ParallelWorldEnv& e) { return ToNumpy(e.terminated()); }, nb::rv_policy::move)
      .def_prop_ro("truncated", &ParallelWorldEnv::truncated)
      .def_prop_ro("done", &ParallelWorldEnv::done)
      .def_prop_ro("steps", [](const ParallelWorldEnv& e) { return e.world().steps(); })
      .def_prop_ro("dt", [](const ParallelWorldEnv& e) { return e.world().config().world.dt; })
      .def_prop_ro("status", [](const ParallelWorldEnv& e) {
        switch (e.world().status()) {
          case TrialStatus::kRunning: return "running";
          case TrialStatus::kSuccess: return "success";
          case TrialStatus::kCollision: return "collision";
          case TrialStatus::kTimeout: return "timeout";
        }
        return "running";
      })
      .def_prop_ro("positions", [](const ParallelWorldEnv& e) {
        std::vector<float> p;
        for (const Robot& r : e.world().robots()) {
          p.push_back(static_cast<float>(r.position.x));
          p.push_back(static_cast<float>(r.position.y));
        }
        return ToNumpy(p, e.robots(), 2);
      }, nb::rv_policy::move)
      .def_prop_ro("positions64", [](const ParallelWorldEnv& e) {
        nb::list out;
        for (const Robot& r : e.world().robots()) out.append(nb::make_tuple(r.position.x, r.position.y));
        return out;
      })
      .def_prop_ro("goals", [](const ParallelWorldEnv& e) {
        nb::list out;
        for (const Robot& r : e.world().robots()) out.append(nb::make_tuple(r.goal.x, r.goal.y));
        return out;
      })
      .def_prop_ro("arrival_steps", [](const ParallelWorldEnv& e) {
        nb::list out;
        const double dt = e.world().config().world.dt;
        for (const Robot& r : e.world().robots()) {
          if (r.arrived)
            out.append(nb::int_(static_cast<long>(std::lround(r.arrival_time / dt))));
          else
            out.append(nb::none());
        }
        return out;
      })
      .def_prop_ro("map_size", [](const ParallelWorldEnv& e) { return e.spec().scenario.map_size; });
}

void BindBatchWorld(nb::module_& m) {
  nb::class_<BatchWorldEnv>(m, "BatchWorld",
                            "Many 2-D worlds stepped together on threads; slot s = world s // robots, robot s % robots.")
      .def("__init__",
           [](BatchWorldEnv* self, int worlds, const std::string& layout, double map_size, int robots, int obstacles,
              int static_obstacles, double start_jitter, const std::string& config, double action_clip, uint64_t seed,
              int threads) {
             ParallelEnvSpec spec =
                 MakeSpec(layout, map_size, robots, obstacles, static_obstacles, start_jitter, config, action_clip);
             new (self) BatchWorldEnv(spec, worlds, seed, threads);
           },
           "worlds"_a, "layout"_a = "circle", "map_size"_a = 10.0, "robots"_a = 10, "obstacles"_a = 0,
           "static_obstacles"_a = 0, "start_jitter"_a = 0.0, "config"_a = "models/configs/swarmnav.yaml",
           "action_clip"_a = 1.5, "seed"_a = 0, "threads"_a = 2)
      .def("reset", &BatchWorldEnv::Reset, "seed"_a)
      .def(
          "step",
          [](BatchWorldEnv& e, const ActionArray& actions) {
            const std::span<const float> a = CheckedActions(actions, e.slots());
            nb::gil_scoped_release release;
            e.Step(a);
          },
          "actions"_a)
      .def(
          "step_zero",
          [](BatchWorldEnv& e, int steps) {
            nb::gil_scoped_release release;
            e.StepZero(steps);
          },
          "steps"_a, "steps with zero actions in C++ alone (the benchmark's baseline)")
      .def_prop_ro("slots", &BatchWorldEnv::slots)
      .def_prop_ro("obs_dim", &BatchWorldEnv::obs_dim)
      .def_prop_ro("episodes", &BatchWorldEnv::episodes)
      .def_prop_ro("obs", [](const BatchWorldEnv& e) { return ToNumpy(e.obs(), e.slots(), e.obs_dim()); }, nb::rv_policy::move)
      .def_prop_ro("final_obs", [](const BatchWorldEnv& e) { return ToNumpy(e.final_obs(), e.slots(), e.obs_dim()); },
                   nb::rv_policy::move)
      .def_prop_ro("active", [](const BatchWorldEnv& e) { return ToNumpy(e.active()); }, nb::rv_policy::move)
      .def_prop_ro("rewards", [](const BatchWorldEnv& e) { return ToNumpy(e.rewards(), e.slots(), 1); }, nb::rv_policy::move)
      .def_prop_ro("terminated", [](const BatchWorldEnv& e) { return ToNumpy(e.terminated()); }, nb::rv_policy::move)
      .def_prop_ro("truncated", [](const BatchWorldEnv& e) { return ToNumpy(e.truncated()); }, nb::rv_policy::move);
}

#ifdef SWARMNAV_PYTHON_MUJOCO
void BindMujocoScene(nb::module_& m) {
  // Importing swarmnav registers the engine plugin (with the learned policy's planners), as loading
  // libswarmnav_mujoco.so does: the mujoco bindings then load the shipped scenes.
  RegisterEnginePlugin(MakePolicyOrDefaultPlanner);
  nb::class_<MujocoScene>(m, "MujocoScene", "One MuJoCo scene, every car an agent (the trainer's MuJoCo back-end).")
      .def(nb::init<const std::string&, const std::string&, const std::string&>(), "scene"_a, "options"_a = "",
           "config"_a = "models/configs/swarmnav_mujoco.yaml")
      .def("reset", &MujocoScene::Reset, "seed"_a)
      .def(
          "step",
          [](MujocoScene& e, const ActionArray& actions) {
            const std::span<const float> a = CheckedActions(actions, e.slots());
            nb::gil_scoped_release release;
            e.Step(a);
          },
          "actions"_a)
      .def_prop_ro("cars", &MujocoScene::slots)
      .def_prop_ro("obs_dim", &MujocoScene::obs_dim)
      .def_prop_ro("names", &MujocoScene::Names)
      .def_prop_ro("time", &MujocoScene::Time)
      .def_prop_ro("obs", [](const MujocoScene& e) { return ToNumpy(e.env().obs(), e.slots(), e.obs_dim()); },
                   nb::rv_policy::move)
      .def_prop_ro("active", [](const MujocoScene& e) { return ToNumpy(e.env().active()); }, nb::rv_policy::move)
      .def_prop_ro("rewards", [](const MujocoScene& e) { return ToNumpy(e.rewards(), e.slots(), 1); }, nb::rv_policy::move)
      .def_prop_ro("dones", [](const MujocoScene& e) { return ToNumpy(e.dones()); }, nb::rv_policy::move)
      .def_prop_ro("collided", [](const MujocoScene& e) { return ToNumpy(e.Collided()); }, nb::rv_policy::move)
      .def_prop_ro("at_goal", [](const MujocoScene& e) { return ToNumpy(e.AtGoal()); }, nb::rv_policy::move)
      .def(
          "render",
          [](MujocoScene& e, int width, int height, const std::string& camera) {
            const render::Frame& f = e.Render(width, height, camera);
            auto* data = new std::vector<uint8_t>(f.rgb);
            nb::capsule owner(data, [](void* p) noexcept { delete static_cast<std::vector<uint8_t>*>(p); });
            const size_t shape[3] = {static_cast<size_t>(f.height), static_cast<size_t>(f.width), 3};
            return nb::ndarray<nb::numpy, uint8_t>(data->data(), 3, shape, owner);
          },
          "width"_a = 640, "height"_a = 480, "camera"_a = "top", nb::rv_policy::move);
}
#endif

void BindPolicy(nb::module_& m) {
  nb::class_<Policy>(m, "Policy", "A SwarmNav policy checkpoint, run torch-free as swarmnav eval runs it.")
      .def(nb::init<const std::string&>(), "path"_a)
      .def("mean", &Policy::Mean, "obs"_a, "The mean action of each observation row.")
      .def_prop_ro("obs_dim", &Policy::obs_dim)
      .def_prop_ro("path", &Policy::path)
      .def_prop_ro("method", &Policy::method);
}

}  // namespace
}  // namespace swarmnav

NB_MODULE(_swarmnav, m) {
  using namespace swarmnav;
  m.doc() = "SwarmNav's C++ core: the 2-D world as a multi-agent environment and the torch-free policy.";
  nb::register_exception_translator([](const std::exception_ptr& p, void*) {
    try {
      std::rethrow_exception(p);
    } catch (const InputError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  });
  BindWorld2D(m);
  BindBatchWorld(m);
#ifdef SWARMNAV_PYTHON_MUJOCO
  BindMujocoScene(m);
#endif
  BindPolicy(m);
}
