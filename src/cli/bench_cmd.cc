// swarmnav bench: Google Benchmark of planner and policy step cost against swarm size. Every ratio printed
// at the end is against a baseline measured in the same run (the 10-robot case of the same method, and
// ORCA at the same swarm size).
#include <benchmark/benchmark.h>

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <regex>
#include <map>
#include <sstream>

#include "cli/bench_cases.h"
#include "cli/command.h"
#include "cli/planner_choice.h"
#if defined(SWARMNAV_ROLLOUT_LAYER) && defined(SWARMNAV_RENDER_LAYER)
#include <filesystem>

#include <chrono>

#include "core/data_path.h"
#include "plugin/rollout.h"
#include "render/recorder.h"
#include "render/scene_agents.h"
#include "sim/car_spec.h"
#include "sim/mj_model.h"
#include "sim/mjcf_text.h"
#include "sim/scene.h"
#define SWARMNAV_BENCH_VIDEO 1
#endif
#ifdef SWARMNAV_WITH_TORCH
#include <filesystem>
#include <fstream>

#include "policy/training_module.h"

#include <fcntl.h>
#include <link.h>
#include <spawn.h>
#include <sys/wait.h>

#include <cstring>

extern char** environ;
#endif

namespace swarmnav::cli {
namespace {

// Collects the per-iteration wall time of every run while printing the usual console table.
class CollectingReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& r : runs)
      if (r.run_type == Run::RT_Iteration && r.iterations > 0)
        seconds[r.benchmark_name()] = r.real_accumulated_time / static_cast<double>(r.iterations);
  }
  std::map<std::string, double> seconds;
};

#ifdef SWARMNAV_BENCH_VIDEO
// MuJoCo rollouts with the ORCA brain, every physics step and the whole control loop (LiDAR,
// perception, planner, controller, safety filter), timed end to end: the shipped 4-car circle with 2
// pedestrians (72-ray LiDAR) for 30 s, the same with a 640x480, 30 fps H.264 recording, and a generated
// 30-car circle with 4 pedestrians for 20 s, on the threads `swarmnav rollout` uses by default (2) and
// the 30-car circle also on one. Each reports simulated / wall seconds (real-time factor).
struct RolloutBench {
  RolloutBench(std::string scene_, double seconds_, bool video_, int repeats_, int threads_ = 2, int render_threads_ = 2)
      : scene(std::move(scene_)), seconds(seconds_), video(video_), repeats(repeats_), threads(threads_),
        render_threads(render_threads_) {}
  std::string scene;     // "" for the generated 30-car scene
  double seconds = 30.0;
  bool video = false;
  // The same rollout this many times (identical runs); the row reports the median run (its wall time
  // and profile) and the fastest and slowest, since a shared machine has slow spells of a second.
  int repeats = 1;
  double fastest = std::nan(""), slowest = std::nan("");  // wall seconds
  int threads = 2;       // RolloutOptions::threads
  int render_threads = 2;  // RecorderOptions::render_threads
  double sim_time = std::nan(""), wall_time = std::nan("");
  int frames = 0;
  RolloutProfile profile;  // where the run's wall time went (RunRollout's own timers)
  double plugin = std::nan("");  // the engine plugin's work inside mj_step [s]
  double setup = std::nan("");  // loading the model and attaching the plugin [s]
  // The same scene's physics alone: as many plain mj_step calls on it with its <extension> block
  // removed (no plugin; the cars stand with zero ctrl) [wall s].
  double plain = std::nan("");
};

std::string ThirtyCarScene() {
  SceneSpec spec;
  spec.layout = "circle";
  spec.cars = 30;
  spec.pedestrians = 4;
  spec.map_size = 12.0;
  spec.seed = 3;
  spec.planner = "orca";
  spec.command = "swarmnav scene --layout circle --cars 30 --pedestrians 4 --map 12 --seed 3 --planner orca";
  CarSpec car = CarSpecFromUrdf(ResolveDataPath("models/cars/ackermann_car.urdf"));
  ValidateCarSpec(car);
  const std::string path =
      (std::filesystem::temp_directory_path() / ("swarmnav_bench_30cars_" + std::to_string(::getpid()) + ".xml")).string();
  WriteTextFileAtomically(path, SceneXml(spec, car));
  return path;
}

void RolloutCase(benchmark::State& state, RolloutBench& b) {
  const std::string scene = b.scene.empty() ? ThirtyCarScene() : ResolveDataPath(b.scene);
  const std::string mp4 =
      (std::filesystem::temp_directory_path() / ("swarmnav_bench_" + std::to_string(::getpid()) + ".mp4")).string();
  struct Run {
    double wall, sim, setup;
    int frames;
    RolloutProfile profile;
    double plugin;
  };
  std::vector<Run> runs;
  for (auto _ : state) {
   for (int rep = 0; rep < b.repeats; ++rep) {
    RolloutOptions o;
    o.scene = scene;
    o.planner = "orca";
    o.seconds = b.seconds;
    o.seed = 1;
    o.stop_when_done = false;
    o.threads = b.threads;
    render::RecorderOptions ro;
    ro.video_path = mp4;
    ro.render.width = 640;
    ro.render.height = 480;
    ro.render_threads = b.render_threads;
    std::unique_ptr<render::Recorder> rec;
    if (b.video)
      o.on_step = [&](const mjModel* m, mjData* d) {
        if (!rec) rec = render::Recorder::Create(m, ro, render::AgentTracksFromScene(m, scene));
        rec->Observe(d);
      };
    const auto t0 = std::chrono::steady_clock::now();
    const RolloutResult r = RunRollout(o);
    const auto t1 = std::chrono::steady_clock::now();
    int frames = 0;
    if (rec) {
      rec->Finish();
      frames = rec->frames();
    }
    const auto t2 = std::chrono::steady_clock::now();
    Run run{std::chrono::duration<double>(t2 - t0).count(), r.sim_time,
            std::chrono::duration<double>(t1 - t0).count() - r.wall_time, frames, r.profile, r.plugin_seconds};
    run.profile.video += std::chrono::duration<double>(t2 - t1).count();  // the recorder's final flush
    run.profile.wall = run.wall;
    runs.push_back(run);
   }
  }
  std::sort(runs.begin(), runs.end(), [](const Run& x, const Run& y) { return x.wall < y.wall; });
  const Run& median = runs[runs.size() / 2];
  b.wall_time = median.wall;
  b.sim_time = median.sim;
  b.setup = median.setup;
  b.frames = median.frames;
  b.profile = median.profile;
  b.plugin = median.plugin;
  b.fastest = runs.front().wall;
  b.slowest = runs.back().wall;
  if (!b.video) {  // the baseline: the same number of plain mj_step calls without the plugin
    std::ifstream in(scene);
    std::stringstream text;
    text << in.rdbuf();
    const std::string xml = std::regex_replace(text.str(), std::regex("<extension>[\\s\\S]*?</extension>"), "");
    MjModelPtr m = LoadModelFromString(xml, scene + " without its plugin");
    MjDataPtr d = MakeData(m.get());
    const long steps = std::lround(b.sim_time / m->opt.timestep);
    const auto p0 = std::chrono::steady_clock::now();
    for (long k = 0; k < steps; ++k) mj_step(m.get(), d.get());
    b.plain = std::chrono::duration<double>(std::chrono::steady_clock::now() - p0).count();
  }
  std::error_code ec;
  std::filesystem::remove(mp4, ec);
  if (b.scene.empty()) std::filesystem::remove(scene, ec);
}
#endif

#ifdef SWARMNAV_WITH_TORCH
// Training throughput: 4 PPO epochs of a dense-swarm stage (8 worlds of 20-40 robots, 5 dynamic
// obstacles, 10-20 m maps, 128 steps per epoch) from a fresh network, with `swarmnav train --threads`
// = threads (torch's threads; the rollout's forward passes and the update). Reports robot-steps per
// second of the rollout (collection: world steps, observations, rewards, forward passes) and of the
// PPO update.
struct TrainThroughput {
  double collect = std::nan(""), update = std::nan("");  // robot-steps per wall second
};

void TrainBench(benchmark::State& state, int threads, TrainThroughput& out) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("swarmnav_train_bench_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  {
    std::ofstream cfg(dir / "bench.yaml");
    cfg << "training:\n  envs: 8\n  rollout_steps: 128\n  update_epochs: 10\n  minibatches: 8\n"
           "  lr_actor: 3.0e-4\n  lr_critic: 1.0e-3\n  reward_scale: 0.1\n  collision_penalty: 100\n"
           "  eval_every: 0\n  eval_trials: 1\n  checkpoint_every: 1000\n"
           "stages:\n  - name: dense\n    epochs: 4\n    robots: [20, 40]\n    obstacles: 5\n"
           "    map_size: [10, 20]\n    layouts: [circle, random]\n    use_ap: true\n"
           "    eval_robots: 2\n    eval_map: 4\n";
  }
  for (auto _ : state) {
    TrainOptions o;
    o.config_path = (dir / "bench.yaml").string();
    o.out_dir = (dir / ("run" + std::to_string(threads))).string();
    o.seed = 1;
    o.threads = threads;
    o.quiet = true;
    const TrainResult r = RunTrainingModule(o);
    double rollout_s = 0, update_s = 0;
    for (const EpochStats& e : r.epochs) {
      rollout_s += e.rollout_s;
      update_s += e.update_s;
    }
    const double steps = r.epochs.empty() ? 0.0 : static_cast<double>(r.epochs.back().env_steps);
    out.collect = steps / rollout_s;
    out.update = steps / update_s;
    state.counters["collect_robot_steps_per_s"] = out.collect;
    state.counters["update_robot_steps_per_s"] = out.update;
  }
  std::error_code ec;
  fs::remove_all(dir, ec);
}
#endif

#ifdef SWARMNAV_WITH_TORCH
// Start-up: wall seconds from spawn to exit of `swarmnav --help` (this binary), median of `runs`, and the
// same with the training module's libtorch preloaded (LD_PRELOAD of its libtorch.so, which brings
// libtorch_cpu, libc10 and the rest): what every process paid while swarmnav linked libtorch. The two
// alternate, so a slower spell of the machine falls on both.
struct StartupBench {
  double plain = std::nan(""), with_torch = std::nan("");
  std::string preload;  // the libtorch.so preloaded
};

double SpawnSeconds(const std::string& preload) {
  std::vector<std::string> env_text;
  for (char** e = environ; *e; ++e)
    if (std::strncmp(*e, "LD_PRELOAD=", 11) != 0) env_text.emplace_back(*e);
  if (!preload.empty()) env_text.push_back("LD_PRELOAD=" + preload);
  std::vector<char*> env;
  for (std::string& s : env_text) env.push_back(s.data());
  env.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 2, "/dev/null", O_WRONLY, 0);
  char arg0[] = "swarmnav", arg1[] = "--help";
  char* argv[] = {arg0, arg1, nullptr};
  const auto t0 = std::chrono::steady_clock::now();
  pid_t pid = 0;
  const int err = posix_spawn(&pid, "/proc/self/exe", &fa, nullptr, argv, env.data());
  posix_spawn_file_actions_destroy(&fa);
  if (err != 0) throw std::runtime_error(std::string("start-up bench: cannot start swarmnav: ") + std::strerror(err));
  int status = 0;
  waitpid(pid, &status, 0);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) throw std::runtime_error("start-up bench: swarmnav --help failed");
  return s;
}

void StartupCase(benchmark::State& state, StartupBench& out) {
  for (auto _ : state) {
    LoadTrainingModule();
    out.preload.clear();
    dl_iterate_phdr(
        [](dl_phdr_info* info, size_t, void* data) {
          const std::string name = info->dlpi_name ? info->dlpi_name : "";
          const size_t slash = name.rfind('/');
          if (name.compare(slash == std::string::npos ? 0 : slash + 1, 12, "libtorch.so.") == 0 ||
              name.substr(slash == std::string::npos ? 0 : slash + 1) == "libtorch.so")
            *static_cast<std::string*>(data) = name;
          return 0;
        },
        &out.preload);
    if (out.preload.empty()) throw std::runtime_error("start-up bench: the training module loaded no libtorch.so");
    std::vector<double> plain, torch;
    for (int k = 0; k < 9; ++k) {
      plain.push_back(SpawnSeconds(""));
      torch.push_back(SpawnSeconds(out.preload));
    }
    std::sort(plain.begin(), plain.end());
    std::sort(torch.begin(), torch.end());
    out.plain = plain[plain.size() / 2];
    out.with_torch = torch[torch.size() / 2];
    state.counters["startup_s"] = out.plain;
    state.counters["startup_with_torch_s"] = out.with_torch;
  }
}
#endif

// Median and range of `values` as "median (min-max)".
std::string Spread(std::vector<double> values, const char* format) {
  if (values.empty()) return "n/a";
  std::sort(values.begin(), values.end());
  const size_t n = values.size();
  const double median = n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
  char buf[128];
  std::string f = std::string(format) + " (" + format + "-" + format + ")";
  std::snprintf(buf, sizeof buf, f.c_str(), median, values.front(), values.back());
  return buf;
}

void PrintClassicSummary(const OrcaClassicCase& classic) {
  using S = ClassicSensing;
  const auto& knn = classic.runs(S::kNearest);
  const std::pair<const char*, S> rows[] = {
      {"hash_grid_sort", S::kHashGridSort}, {"gather_and_sort", S::kGatherAndSort}, {"nearest (k-NN)", S::kNearest}};
  size_t members = 0;
  for (const auto& row : rows) members = std::max(members, classic.runs(row.second).size());
  if (members == 0) return;
  std::printf("\nORCA classic circle (250 agents, radius 200, dt 0.25, neighbour dist 15, 10 neighbours, horizons "
              "10/10, radius 1.5, max speed 2, preferred speed 1), whole runs of %zu starts rotated by k*1e-6 rad; "
              "CPU time per step, median (range) over the ensemble:\n",
              members);
  std::vector<double> steps, overlaps;
  for (const auto& row : rows) {
    if (classic.runs(row.second).empty()) continue;
    for (const auto& r : classic.runs(row.second)) {
      steps.push_back(r.steps);
      overlaps.push_back(static_cast<double>(r.overlap_steps));
    }
    break;
  }
  std::printf("  steps until all arrive %s, agent-steps overlapping %s\n", Spread(steps, "%.0f").c_str(),
              Spread(overlaps, "%.0f").c_str());
  std::printf("  %-16s %22s %22s %22s %22s\n", "sensing", "step us", "sense us", "plan us", "world us");
  for (const auto& [name, sensing] : rows) {
    const auto& runs = classic.runs(sensing);
    if (runs.empty()) continue;
    std::vector<double> total, sense, plan, world;
    for (const auto& r : runs) {
      total.push_back(r.cpu_total() * 1e6 / r.steps);
      sense.push_back(r.cpu.sense * 1e6 / r.steps);
      plan.push_back(r.cpu.plan * 1e6 / r.steps);
      world.push_back(r.cpu.world * 1e6 / r.steps);
    }
    std::printf("  %-16s %22s %22s %22s %22s\n", name, Spread(total, "%.1f").c_str(), Spread(sense, "%.1f").c_str(),
                Spread(plan, "%.1f").c_str(), Spread(world, "%.1f").c_str());
  }
  for (const auto& [name, sensing] : rows) {
    const auto& base = classic.runs(sensing);
    if (sensing == S::kNearest || base.empty() || base.size() != knn.size()) continue;
    std::vector<double> step_ratio, sense_ratio;
    bool same = true;
    for (size_t k = 0; k < base.size(); ++k) {
      step_ratio.push_back(base[k].cpu_total() / knn[k].cpu_total());
      sense_ratio.push_back(base[k].cpu.sense / knn[k].cpu.sense);
      same = same && base[k].steps == knn[k].steps && base[k].overlap_steps == knn[k].overlap_steps &&
             base[k].min_separation == knn[k].min_separation;
    }
    std::printf("  %s / nearest, per member: whole step %sx, sensing %sx; the runs are %s\n", name,
                Spread(step_ratio, "%.2f").c_str(), Spread(sense_ratio, "%.2f").c_str(),
                same ? "identical (steps, overlaps, min gap)" : "NOT IDENTICAL");
  }
}

struct BenchArgs {
  std::string methods = "orca,rvo,pca", filter = ".", config = "models/configs/swarmnav.yaml";
  double min_time = 0.2;
  int ensemble = 5;
  bool with_policy = true;
};

// Per-run state of the benchmark set: the cases stay alive while Google Benchmark runs them, the
// results objects are filled by the cases and read by the summaries.
struct BenchSet {
  std::vector<std::string> methods;
  const std::vector<int> sizes = {10, 100, 1000};
  const std::vector<int> policy_sizes = {1, 10, 60, 640};
  bool policy = false;
  std::vector<std::unique_ptr<BenchCase>> cases;
  std::unique_ptr<OrcaClassicCase> classic;
#ifdef SWARMNAV_BENCH_VIDEO
  // Repeats: the 4-car row 5 times, the 30-car and the 20-second video rows 3.
  RolloutBench four{"models/scenes/real_circle_pedestrians.xml", 30.0, false, 5};
  RolloutBench four_video{"models/scenes/real_circle_pedestrians.xml", 30.0, true, 3};
  RolloutBench four_video_one{"models/scenes/real_circle_pedestrians.xml", 30.0, true, 3, 2, 1};
  RolloutBench thirty{"", 20.0, false, 3};
  RolloutBench thirty_one{"", 20.0, false, 3, 1};
#endif
#ifdef SWARMNAV_WITH_TORCH
  TrainThroughput train1, train2;
  StartupBench startup;
#endif
};

void RegisterPlanCase(BenchSet& set, const std::string& method, const PlannerFactory& factory,
                      const Config& config, int robots) {
  set.cases.push_back(std::make_unique<BenchCase>(method, factory, config, robots));
  BenchCase* c = set.cases.back().get();
  benchmark::RegisterBenchmark(("plan/" + method + "/robots:" + std::to_string(robots)).c_str(),
                               [c](benchmark::State& st) { c->RunPlan(st); })
      ->Unit(benchmark::kMicrosecond);
}

// The planners' step per swarm size, the learned policy's when its checkpoint loads.
void RegisterPlanCases(BenchSet& set, const Config& config, bool with_policy) {
  for (const auto& m : set.methods) {
    const PlannerFactory factory = MakePlannerFactory(m, "", config);
    for (int n : set.sizes) RegisterPlanCase(set, m, factory, config, n);
  }
  if (!with_policy) return;
  try {
    const PlannerFactory factory = MakePlannerFactory("swarmnav", "", config);
    for (int n : set.policy_sizes) RegisterPlanCase(set, "swarmnav", factory, config, n);
    set.policy = true;
  } catch (const InputError& e) {
    std::fprintf(stderr, "bench: skipping the learned policy: %s\n", e.what());
  }
}

void RegisterWholeRunCases(BenchSet& set, int ensemble) {
  set.classic = std::make_unique<OrcaClassicCase>(ensemble);
  OrcaClassicCase* classic = set.classic.get();
  benchmark::RegisterBenchmark("orca_classic_250/whole_runs", [classic](benchmark::State& st) { classic->RunEnsemble(st); })
      ->Iterations(1)
      ->Unit(benchmark::kSecond);
#ifdef SWARMNAV_BENCH_VIDEO
  for (auto& [name, b] : {std::pair<const char*, RolloutBench*>{"rollout/4cars_2peds_30s/no_video", &set.four},
                          {"rollout/4cars_2peds_30s/video_640x480_30fps", &set.four_video},
                          {"rollout/4cars_2peds_30s/video_640x480_30fps_1renderer", &set.four_video_one},
                          {"rollout/30cars_4peds_20s/no_video", &set.thirty},
                          {"rollout/30cars_4peds_20s/no_video_1thread", &set.thirty_one}}) {
    RolloutBench* bp = b;
    benchmark::RegisterBenchmark(name, [bp](benchmark::State& st) { RolloutCase(st, *bp); })
        ->Iterations(1)
        ->Unit(benchmark::kSecond);
  }
#endif
#ifdef SWARMNAV_WITH_TORCH
  StartupBench* startup = &set.startup;
  TrainThroughput* train1 = &set.train1;
  TrainThroughput* train2 = &set.train2;
  benchmark::RegisterBenchmark("startup/help", [startup](benchmark::State& st) { StartupCase(st, *startup); })
      ->Iterations(1)
      ->Unit(benchmark::kSecond);
  benchmark::RegisterBenchmark("train/dense/threads:1", [train1](benchmark::State& st) { TrainBench(st, 1, *train1); })
      ->Iterations(1)
      ->Unit(benchmark::kSecond);
  benchmark::RegisterBenchmark("train/dense/threads:2", [train2](benchmark::State& st) { TrainBench(st, 2, *train2); })
      ->Iterations(1)
      ->Unit(benchmark::kSecond);
#endif
}

// Runs the registered benchmarks matching --filter; a bad or empty pattern is refused.
void RunRegistered(const BenchArgs& a, CollectingReporter& reporter) {
  std::string min_time = "--benchmark_min_time=" + std::to_string(a.min_time);
  try {
    const std::regex check(a.filter);  // Google Benchmark would report a bad pattern and run nothing
  } catch (const std::regex_error& e) {
    throw InputError("--filter: '" + a.filter + "' is not a valid regular expression (" + e.what() + ")");
  }
  std::string filter = "--benchmark_filter=" + a.filter;
  std::vector<char*> argv = {const_cast<char*>("swarmnav-bench"), min_time.data(), filter.data()};
  int argc = static_cast<int>(argv.size());
  benchmark::Initialize(&argc, argv.data());
  if (benchmark::RunSpecifiedBenchmarks(&reporter) == 0)
    throw InputError("--filter: '" + a.filter + "' matches no benchmark (swarmnav bench --filter . runs them all)");
}

void PrintPlanSummary(const BenchSet& set, const CollectingReporter& reporter) {
  std::printf("\nPer robot-step cost and ratios (baselines measured in this run):\n");
  std::printf("%-10s %7s %14s %16s %14s\n", "method", "robots", "us/robot-step", "x vs 10 robots", "x vs ORCA");
  auto get = [&](const std::string& m, int n) {
    auto it = reporter.seconds.find("plan/" + m + "/robots:" + std::to_string(n));
    return it == reporter.seconds.end() ? std::nan("") : it->second * 1e6 / n;
  };
  std::vector<std::string> all = set.methods;
  if (set.policy) all.push_back("swarmnav");
  for (const auto& m : all) {
    const auto& ns = m == "swarmnav" ? set.policy_sizes : set.sizes;
    for (int n : ns) {
      const double us = get(m, n);
      if (std::isnan(us)) continue;
      std::printf("%-10s %7d %14.3f %16.2f %14.2f\n", m.c_str(), n, us, us / get(m, 10), us / get("orca", n));
    }
  }
}

#ifdef SWARMNAV_WITH_TORCH
void PrintTrainAndStartupSummary(const BenchSet& set) {
  const TrainThroughput& train1 = set.train1;
  const TrainThroughput& train2 = set.train2;
  if (!std::isnan(train1.collect) || !std::isnan(train2.collect)) {
    std::printf("\nTraining throughput (4 PPO epochs, 8 worlds of 20-40 robots, robot-steps per wall second):\n");
    std::printf("%-8s %14s %14s\n", "threads", "collection", "PPO update");
    for (const auto& [n, t] : {std::pair{1, train1}, std::pair{2, train2}})
      if (!std::isnan(t.collect)) std::printf("%-8d %14.0f %14.0f\n", n, t.collect, t.update);
    if (!std::isnan(train1.collect) && !std::isnan(train2.collect))
      std::printf("2 threads vs 1: collection %.2fx, update %.2fx\n", train2.collect / train1.collect,
                  train2.update / train1.update);
  }
  const StartupBench& startup = set.startup;
  if (!std::isnan(startup.plain)) {
    std::printf("\nStart-up (`swarmnav --help`, spawn to exit, median of 9; libtorch is loaded only by training):\n");
    std::printf("  swarmnav                                   %7.3f s\n", startup.plain);
    std::printf("  with libtorch preloaded (as when linked)   %7.3f s   %.1fx the start-up of swarmnav\n",
                startup.with_torch, startup.with_torch / startup.plain);
  }
}
#endif

#ifdef SWARMNAV_BENCH_VIDEO
void PrintRolloutRow(const char* name, const RolloutBench& b) {
  std::printf("  %-58s %6.2f s wall  %6.2fx real time", name, b.wall_time, b.sim_time / b.wall_time);
  if (b.video) std::printf("  %5.1f frames per wall second", b.frames / b.wall_time);
  if (b.repeats > 1)
    std::printf("  (median of %d runs; %.2f-%.2fx)", b.repeats, b.sim_time / b.slowest, b.sim_time / b.fastest);
  std::printf("\n");
  const RolloutProfile& p = b.profile;
  const double w = p.wall / 100.0;
  if (!std::isnan(b.plain) && !std::isnan(b.plugin)) {
    const double stepping = p.physics + b.plugin;
    std::printf("    the engine plugin's share of mj_step: %.1f %% (%.3f of %.3f s); plain mj_step of the scene without the "
                "plugin %.3f s: mj_step with it %.2fx\n",
                100.0 * b.plugin / stepping, b.plugin, stepping, b.plain, stepping / b.plain);
  }
  std::printf("    profile (%% of wall): physics %.1f, LiDAR rays %.1f, readout %.1f, perception %.1f, "
              "planner %.1f, control+safety %.1f, pedestrians %.1f, bookkeeping %.1f, video %.1f, setup (load, "
              "attach) %.1f; accounted %.1f\n",
              p.physics / w, p.sensors / w, p.measure / w, p.perception / w, p.planner / w, p.control / w,
              p.pedestrians / w, p.bookkeeping / w, p.video / w, b.setup / w, (p.accounted() + b.setup) / w);
}

void PrintRolloutSummary(const BenchSet& set) {
  const std::pair<const char*, const RolloutBench*> rows[] = {
      {"4 cars + 2 pedestrians, 30 s (real_circle_pedestrians)", &set.four},
      {"  the same with a 640x480 30 fps mp4", &set.four_video},
      {"  the same mp4 with 1 renderer (--render-threads 1)", &set.four_video_one},
      {"30 cars + 4 pedestrians, 20 s (generated circle, 12 m)", &set.thirty},
      {"  the same on 1 thread (--threads 1)", &set.thirty_one}};
  bool any = false;
  for (const auto& row : rows) any = any || !std::isnan(row.second->wall_time);
  if (!any) return;
  std::printf("\nMuJoCo rollouts (ORCA brain, 72-ray LiDAR, whole control loop; simulated / wall seconds; per-car work\n"
              "on 2 threads and video frames by 2 renderers as `swarmnav rollout` runs them, physics and planner on one):\n");
  for (const auto& [name, b] : rows)
    if (!std::isnan(b->wall_time)) PrintRolloutRow(name, *b);
  auto ratio = [](const char* what, const RolloutBench& num, const RolloutBench& den) {
    if (!std::isnan(num.wall_time) && !std::isnan(den.wall_time))
      std::printf("  %s wall time: %.2fx\n", what, num.wall_time / den.wall_time);
  };
  ratio("video / no video", set.four_video, set.four);
  ratio("video, 1 renderer / 2 renderers", set.four_video_one, set.four_video);
  ratio("30 cars, 1 thread / 2 threads", set.thirty_one, set.thirty);
}
#endif

// bench, top to bottom: register the cases, run those --filter selects, print the ratio summaries.
int RunBench(const BenchArgs& a) {
  const Config config = LoadCliConfig(a.config);
  BenchSet set;
  set.methods = SplitList(a.methods);
  RegisterPlanCases(set, config, a.with_policy);
  RegisterWholeRunCases(set, a.ensemble);
  CollectingReporter reporter;
  RunRegistered(a, reporter);
  PrintPlanSummary(set, reporter);
  PrintClassicSummary(*set.classic);
#ifdef SWARMNAV_WITH_TORCH
  PrintTrainAndStartupSummary(set);
#endif
#ifdef SWARMNAV_BENCH_VIDEO
  PrintRolloutSummary(set);
#endif
  return 0;
}

SWARMNAV_COMMAND("bench", "Benchmark planner/policy step time against swarm size (Google Benchmark)", [](CLI::App& sub) {
  auto a = std::make_shared<BenchArgs>();
  sub.add_option("--methods", a->methods, "geometric planners to measure")->capture_default_str();
  sub.add_option("--filter", a->filter, "benchmark name regex")->capture_default_str();
  sub.add_option("--min-time", a->min_time, "seconds per benchmark")->capture_default_str()->check(FiniteIn(0.001, 3600, "seconds", "[0.001, 3600]"));
  sub.add_option("--ensemble", a->ensemble, "ORCA classic circle: whole runs per sensing path (perturbed starts)")
      ->capture_default_str()
      ->check(CLI::Range(1, 100));
  sub.add_option("--config", a->config, "YAML config")->capture_default_str();
  sub.add_flag("!--no-policy", a->with_policy, "skip the learned policy");
  return [a] { return RunBench(*a); };
});

}  // namespace
}  // namespace swarmnav::cli
