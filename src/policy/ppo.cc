// PPO for the shared SwarmNav actor-critic, CleanRL style: RunTraining at the bottom reads top to bottom.
//   CheckInputs -> InitNetwork -> Resume -> InitOptimizer -> OpenLog; for each stage of the curriculum
//   (Sec. IV-F) BeginStage, and for each epoch: SetLearningRates -> TrainEpoch (Collect: `rollout_steps`
//   steps in `envs` worlds, all robots, one batched forward per step -> Advantages: GAE -> Update:
//   `update_epochs` passes of clipped-objective minibatch updates, KL early stop) -> EvaluateEpoch ->
//   EndEpoch (Log: train.csv's row and the progress line; Checkpoint: last.pt, <stage>.pt); Finish: final.pt.
//   The state they share is one Run (and a StageRun per stage).
#include <dlfcn.h>
#include <torch/torch.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <numeric>
#include <random>
#include <sstream>

#include "eval/evaluation.h"
#include "core/file_hash.h"
#include "dist/job.h"
#include "eval/output_schema.h"
#include "policy/checkpoint.h"
#include "policy/network.h"
#include "policy/policy_config.h"
#include "policy/policy_planner.h"
#include "policy/trainer.h"
#include "policy/vec_env.h"

namespace swarmnav {
namespace {

constexpr double kLog2Pi = 1.8378770664093453;

// Threads of the collector (VecEnv's pool). One: with two (and torch on two threads for the forward
// passes) collection measured slower, 0.78x against one (`swarmnav bench --filter train`; 0.75x when
// VecEnv started its threads every step, so it is not the thread start). With two collector threads
// and torch on one it measured 0.98x (2026-12-22, the count overridden by hand in the bench's rows):
// collection is bound by the policy's torch forward pass on one thread, not by stepping the worlds.
// The results are the same for any value (VecEnv's contract).
constexpr int kCollectorThreads = 1;

// With few torch threads OpenBLAS must not spawn its own (oversubscription is ~3× slower).
void LimitBlasThreads() {
  using SetThreads = void (*)(int);
  if (auto f = reinterpret_cast<SetThreads>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads"))) f(1);
}

// Keeps the schema line (logs written before it had none), the header and the first `epochs` rows of
// train.csv (through a temporary file and a rename).
void TruncateLog(const std::string& path, int epochs) {
  std::ifstream in(path);
  std::string text, line;
  for (int k = 0; k <= epochs && std::getline(in, line);) {
    text += line + "\n";
    if (line.empty() || line[0] != '#') ++k;
  }
  in.close();
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::trunc);
    out << text;
    if (!out) throw InputError(tmp + ": cannot write");
  }
  std::filesystem::rename(tmp, path);
}

// Rank 0's parameters on every rank (start and --resume).
void BroadcastParameters(ActorCritic& net) {
  torch::NoGradGuard ng;
  for (torch::Tensor& p : net->parameters()) {
    torch::Tensor c = p.contiguous();
    std::string bytes(reinterpret_cast<const char*>(c.data_ptr<float>()), sizeof(float) * c.numel());
    bytes = dist::Broadcast(bytes);
    std::memcpy(p.data_ptr<float>(), bytes.data(), bytes.size());
  }
}

// The mean gradient over the ranks, identical on every rank (summed on rank 0, then broadcast).
void AverageGradients(ActorCritic& net, int ranks) {
  std::vector<torch::Tensor> params = net->parameters();
  size_t total = 0;
  for (const torch::Tensor& p : params) total += p.numel();
  std::vector<float> flat(total, 0.0f);
  size_t at = 0;
  for (const torch::Tensor& p : params) {
    if (p.grad().defined()) {
      const torch::Tensor g = p.grad().contiguous();
      std::memcpy(flat.data() + at, g.data_ptr<float>(), sizeof(float) * g.numel());
    }
    at += p.numel();
  }
  dist::SumToAll(flat.data(), flat.size());
  const float inv = 1.0f / static_cast<float>(ranks);
  at = 0;
  for (torch::Tensor& p : params) {
    if (!p.grad().defined()) p.mutable_grad() = torch::zeros_like(p);
    float* g = p.mutable_grad().data_ptr<float>();
    for (int64_t i = 0; i < p.numel(); ++i) g[i] = flat[at + i] * inv;
    at += p.numel();
  }
}

// SHA-256 of every parameter's bytes: in a job of several ranks they must stay bit-identical.
std::string ParameterHash(ActorCritic& net) {
  std::string bytes;
  for (const torch::Tensor& p : net->parameters()) {
    const torch::Tensor c = p.contiguous();
    bytes.append(reinterpret_cast<const char*>(c.data_ptr<float>()), sizeof(float) * c.numel());
  }
  return Sha256Hex(bytes);
}

// Throws when the ranks' parameters differ (a collective).
void CheckRanksAgree(ActorCritic& net, int epoch) {
  const std::vector<std::string> hashes = dist::AllGather(ParameterHash(net));
  for (size_t r = 1; r < hashes.size(); ++r)
    if (hashes[r] != hashes[0])
      throw std::runtime_error("train: rank " + std::to_string(r) + "'s parameters differ from rank 0's after epoch " +
                               std::to_string(epoch) + " (data-parallel updates diverged)");
}

std::string RngState(const std::mt19937_64& rng) {
  std::ostringstream os;
  os << rng;
  return os.str();
}

CheckpointMeta MakeMeta(const PolicyConfig& pc, const TrainOptions& opt, int stage, int stage_epoch,
                        int total_epochs, long long env_steps, double best, const std::mt19937_64& rng) {
  CheckpointMeta m = MetaFromConfig(pc);
  m.seed = opt.seed;
  m.commit = opt.commit;
  m.config_source = pc.base.source;
  m.init_from = opt.init_checkpoint;
  m.config_json = ConfigJson(pc);
  m.stage = stage;
  m.stage_epoch = stage_epoch;
  m.total_epochs = total_epochs;
  m.env_steps = env_steps;
  m.best_success = best;
  m.rng_state = RngState(rng);
  m.world_size = dist::Size();
  return m;
}

// Success rate of the current actor (mean action) on the stage's evaluation scenario. Fixed evaluation
// seeds (disjoint from the training scenarios, which come from the trainer's RNG) so evaluations compare.
EvalResult Evaluate(ActorCritic& net, const PolicyConfig& pc, const StageParams& stage, int trials, int threads) {
  const PolicyWeights w = ExportWeights(net);
  EvalSpec spec;
  spec.scenario.layout = stage.eval_layout;
  spec.scenario.map_size = stage.eval_map;
  spec.scenario.robots = stage.eval_robots;
  spec.scenario.dynamic_obstacles = stage.eval_obstacles;
  spec.scenario.static_obstacles = stage.eval_static_obstacles;
  spec.trials = trials;
  spec.seed = 0x5eed0000ULL;
  spec.threads = threads;
  const TableI table = pc.base.table;
  const double clip = pc.training.action_clip;
  const std::string method = pc.training.method;
  const ObservationParams observation = pc.observation;
  return RunEvaluation(method, spec, pc.base,
                       [&] { return std::make_unique<PolicyPlanner>(method, w, table, clip, observation); });
}

// A mujoco stage's evaluation: `trials` worlds of the stage, one episode each, the actor's mean action
// (fixed seed, so evaluations compare), on `threads` threads. Success: every car of the episode arrived
// with no collision.
double EvaluateInEnv(ActorCritic& net, const RolloutEnvFactory& make, const PolicyConfig& pc, const StageParams& stage,
                     int trials, int threads) {
  torch::NoGradGuard no_grad;
  std::unique_ptr<RolloutEnv> env = make(pc, stage, {trials, 0x5eed0000ULL, threads, 1});
  const int A = env->slots(), D = env->obs_dim();
  std::vector<float> actions(static_cast<size_t>(A) * 2), rewards;
  std::vector<uint8_t> dones;
  int episodes = 0, successes = 0;
  while (episodes < trials) {
    const torch::Tensor obs = torch::from_blob(const_cast<float*>(env->obs().data()), {A, D});
    const torch::Tensor mean = net->Forward(obs).first.contiguous();
    std::memcpy(actions.data(), mean.data_ptr<float>(), sizeof(float) * A * 2);
    env->Step(actions, rewards, dones);
    const EpisodeStats es = env->TakeStats();
    episodes += es.episodes;
    successes += es.successes;
  }
  return static_cast<double>(successes) / episodes;
}

// The stage's environment: the 2-D worlds, or the MuJoCo back-end the caller passed.
std::unique_ptr<RolloutEnv> MakeEnv(const PolicyConfig& pc, const StageParams& stage, const TrainOptions& opt,
                                    uint64_t seed) {
  if (stage.mujoco()) return opt.mujoco_env(pc, stage, {pc.stage_envs(stage), seed, opt.threads, 0});
  return std::make_unique<VecEnv>(pc.stage_world(stage), stage, pc.stage_envs(stage), seed,
                                  VecEnvOptions::FromConfig(pc, stage, kCollectorThreads));
}

// train.csv's columns are declared once, with their meaning, in eval/train_log.cc.
constexpr const char* kTrainCsv = "swarmnav.train.csv";

using Clock = std::chrono::steady_clock;
double SecondsSince(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// ---- the training state ----

// What the steps of a run share (one per process; under mpirun one per rank).
struct Run {
  explicit Run(const TrainOptions& o) : opt(o) {}
  const TrainOptions& opt;
  PolicyConfig pc;
  bool root = true;  // rank 0: evaluates, logs and writes
  int ranks = 1;
  std::string last_path;  // <out>/last.pt
  // The trainer's RNG: environment seeds, action noise, minibatch shuffles. Rank 0 draws from the run
  // seed (a one-process run is unchanged); rank r from a seed derived from it.
  std::mt19937_64 rng;
  ActorCritic net{nullptr};
  // Two learning rates: l_a for encoder + actor (group 0), l_v for the critic (group 1).
  std::unique_ptr<torch::optim::Adam> optimizer;
  std::vector<torch::Tensor> actor_params, critic_params;  // their gradients are clipped separately
  // Where the run stands; --resume takes them from last.pt.
  int start_stage = 0, start_epoch = 0, total_epochs = 0;
  long long env_steps = 0;  // the job's robot-steps
  double best = -1.0;       // the stage's best evaluation success so far (< 0: none)
  std::string resume_path;       // the checkpoint --resume reads (last.pt, or its previous copy)
  std::string resume_env_state;  // mid-stage: the worlds as last.pt saved them ("" when it has none)
  std::ofstream csv;             // train.csv (rank 0)
  TrainResult result;
  int epochs_this_run = 0;
  Clock::time_point t0;
};

// One stage's environment and rollout buffers: T steps of A slots (every robot of every world).
struct StageRun {
  int index = 0;
  const StageParams* params = nullptr;
  bool last = false;  // the config's last stage
  std::unique_ptr<RolloutEnv> env;
  int A = 0;
  torch::Tensor obs, act, logp;          // [T, A, D], [T, A, 2], [T, A]
  std::vector<float> values, rewards;    // [T * A]; rewards × training.reward_scale
  std::vector<uint8_t> valid, done;      // [T * A]: the slot's robot acted; its episode ended there
  std::vector<float> step_rewards, actions;  // one step's (A, 2A)
  std::vector<uint8_t> step_dones;
  std::normal_distribution<float> normal{0.0f, 1.0f};
};

// One epoch's rollout sums (valid robot-steps only; rewards before reward_scale).
struct RolloutSums {
  float reward = 0.0f;
  long long steps = 0;
};

// The valid robot-steps of a rollout, flattened: what the PPO update reads.
struct Batch {
  torch::Tensor obs, act, logp, adv, ret, val;
};

// Sums over the minibatches of one epoch's update.
struct UpdateSums {
  double pg = 0, v = 0, entropy = 0, clip = 0;
  double kl_last = 0;  // mean approx-KL of the last update epoch (over the ranks)
  int minibatches = 0;
};

CheckpointMeta MakeMeta(const Run& run, int stage, int stage_epoch, double best) {
  return MakeMeta(run.pc, run.opt, stage, stage_epoch, run.total_epochs, run.env_steps, best, run.rng);
}

// ---- setup ----

// The config (the same file on every rank), --threads and each mujoco stage's scenes, checked before
// anything is written.
void CheckInputs(Run& run) {
  const TrainOptions& opt = run.opt;
  run.pc = LoadPolicyConfig(opt.config_path);
  // Data-parallel PPO under mpirun (dist/job.h): every rank collects in its own worlds, gradients are
  // averaged each minibatch, parameters start from rank 0's; only rank 0 evaluates, logs and writes.
  // This collective also keeps rank 0 from writing before every rank has checked its inputs.
  dist::RequireSame(Sha256File(opt.config_path), "the config file " + opt.config_path);
  run.root = dist::IsRoot();
  run.ranks = dist::Size();
  if (opt.threads < 1) throw InputError("--threads: must be >= 1");
  for (size_t k = 0; k < run.pc.stages.size(); ++k) {
    if (!run.pc.stages[k].mujoco()) continue;
    if (!opt.mujoco_env)
      throw InputError(opt.config_path + ": stages[" + std::to_string(k) +
                       "].backend: mujoco needs a build with the MuJoCo plugin (this trainer has none)");
    const StageParams& st = run.pc.stages[k];
    opt.mujoco_env(run.pc, st, {static_cast<int>(st.scenes.size()), 0, 1, 0});  // refuses a bad scene or key now
  }
}

// torch's threads and seed, the trainer's RNG and the network: fresh, or --init's weights.
void InitNetwork(Run& run) {
  const TrainOptions& opt = run.opt;
  LimitBlasThreads();
  torch::set_num_threads(opt.threads);
  torch::manual_seed(opt.seed);
  run.last_path = (std::filesystem::path(opt.out_dir) / "last.pt").string();
  run.rng.seed(dist::Rank() == 0 ? opt.seed : TrialSeed(opt.seed, dist::Rank()));
  const TableI& table = run.pc.base.table;
  run.net = ActorCritic(run.pc.network, kSelfDim, kSurDim, table.m);
  if (opt.init_checkpoint.empty()) return;
  if (opt.resume) throw InputError("--init " + opt.init_checkpoint + " and --resume exclude each other");
  CheckpointMeta meta;
  run.net = LoadCheckpoint(opt.init_checkpoint, &meta);
  CheckLayout(meta, table, opt.init_checkpoint);
  const NetworkParams& n = meta.network;
  const NetworkParams& want = run.pc.network;
  if (n.gru_hidden != want.gru_hidden || n.actor_hidden != want.actor_hidden || n.critic_hidden != want.critic_hidden)
    throw InputError(SidecarPath(opt.init_checkpoint) + ": network: sizes differ from " + opt.config_path +
                     "'s network section");
}

// --resume: last.pt's network, counters and RNG states, and mid-stage the worlds as they were (one-process
// runs of the 2-D back-end save them), so the run goes on exactly; without them the stage's episodes
// start afresh from a new environment.
void Resume(Run& run) {
  run.resume_path = run.last_path;
  if (!run.opt.resume) return;
  run.resume_path = ResumeCheckpoint(run.last_path);
  CheckpointMeta meta;
  run.net = LoadCheckpoint(run.resume_path, &meta);
  CheckLayout(meta, run.pc.base.table, run.resume_path);
  run.start_stage = meta.stage;
  run.start_epoch = meta.stage_epoch;
  run.total_epochs = meta.total_epochs;
  run.env_steps = meta.env_steps;
  run.best = meta.best_success;
  if (meta.world_size != run.ranks)
    throw InputError(SidecarPath(run.last_path) + ": trainer.world_size: the run was trained on " +
                     std::to_string(meta.world_size) + " rank(s); resume it with the same number (now " +
                     std::to_string(run.ranks) + ")");
  std::istringstream is(run.ranks > 1 && !meta.rank_rng_states.empty() ? meta.rank_rng_states[dist::Rank()]
                                                                         : meta.rng_state);
  is >> run.rng;
  if (!is) throw InputError(SidecarPath(run.last_path) + ": trainer.rng_state: unreadable");
  if (run.start_epoch > 0) run.resume_env_state = LoadEnvState(run.resume_path);
}

// Rank 0's parameters on every rank, then Adam (its state from last.pt on --resume).
void InitOptimizer(Run& run) {
  if (dist::Active()) {
    BroadcastParameters(run.net);
    int64_t n = 0;
    for (const torch::Tensor& p : run.net->parameters()) n += p.numel();
    if (run.root && !run.opt.quiet)
      std::cerr << "[train] data-parallel PPO on " << run.ranks << " ranks: " << n << " parameters, a " << 4 * n
                << "-byte gradient summed on rank 0 and broadcast per minibatch" << std::endl;
  }
  const PolicyConfig& pc = run.pc;
  std::vector<torch::optim::OptimizerParamGroup> groups;
  groups.emplace_back(ActorParameters(run.net), std::make_unique<torch::optim::AdamOptions>(
                                                    torch::optim::AdamOptions(pc.lr_actor()).eps(1e-5)));
  groups.emplace_back(CriticParameters(run.net), std::make_unique<torch::optim::AdamOptions>(
                                                     torch::optim::AdamOptions(pc.lr_critic()).eps(1e-5)));
  run.optimizer = std::make_unique<torch::optim::Adam>(groups, torch::optim::AdamOptions(pc.lr_actor()).eps(1e-5));
  // A resume at the start of a stage that resets the optimiser needs no saved optimiser state.
  const bool resume_into_reset = run.start_epoch == 0 && run.start_stage < static_cast<int>(pc.stages.size()) &&
                                 pc.stages[run.start_stage].reset_optimizer;
  if (run.opt.resume && !resume_into_reset) LoadOptimizer(run.resume_path, *run.optimizer);
  run.actor_params = ActorParameters(run.net);
  run.critic_params = CriticParameters(run.net);
}

// Rank 0: --out and train.csv, new, or on --resume the old log keeping its header and the epochs the
// checkpoint holds (rows written after it, before a kill, are dropped: the resumed run writes them again).
void OpenLog(Run& run) {
  namespace fs = std::filesystem;
  if (!run.root) return;
  const std::string& out_dir = run.opt.out_dir;
  const std::string csv_path = (fs::path(out_dir) / "train.csv").string();
  std::error_code dir_error;
  fs::create_directories(out_dir, dir_error);  // only once the inputs have been read and checked
  if (dir_error) throw InputError("--out " + out_dir + ": cannot create the directory (" + dir_error.message() + ")");
  const bool new_csv = !run.opt.resume || !fs::exists(csv_path);
  if (!new_csv) TruncateLog(csv_path, run.total_epochs);
  run.csv.open(csv_path, new_csv ? std::ios::trunc : std::ios::app);
  if (!run.csv) throw InputError(csv_path + ": cannot write");
  if (new_csv) run.csv << CsvSchemaLine(kTrainCsv) << CsvHeader(kTrainCsv);
}

// ---- one stage ----

// The stage's environment and buffers. Its seed is drawn at the stage's start; a mid-stage resume with
// the saved worlds draws nothing (the trainer's RNG was saved after that draw) and puts the worlds back.
StageRun BeginStage(Run& run, int si) {
  const PolicyConfig& pc = run.pc;
  StageRun st;
  st.index = si;
  st.params = &pc.stages[si];
  st.last = si + 1 == static_cast<int>(pc.stages.size());
  const StageParams& stage = *st.params;
  const bool mid_stage_resume = si == run.start_stage && run.start_epoch > 0;
  const bool restore_env = mid_stage_resume && !run.resume_env_state.empty();
  st.env = MakeEnv(pc, stage, run.opt, restore_env ? 0 : run.rng());
  if (restore_env) {
    try {
      st.env->LoadState(run.resume_env_state);
    } catch (const std::runtime_error& e) {
      throw InputError(run.resume_path + ".env: " + e.what());
    }
  }
  if (stage.reset_optimizer && !mid_stage_resume) run.optimizer->state().clear();
  if (stage.log_std && !mid_stage_resume) {
    torch::NoGradGuard no_grad;
    run.net->log_std.fill_(*stage.log_std);
  }
  const int A = st.A = st.env->slots();
  const int T = pc.training.rollout_steps, D = kSelfDim + pc.base.table.m * kSurDim;
  st.obs = torch::zeros({T, A, D});
  st.act = torch::zeros({T, A, 2});
  st.logp = torch::zeros({T, A});
  const size_t n = static_cast<size_t>(T) * A;
  st.values.resize(n);
  st.rewards.resize(n);
  st.valid.resize(n);
  st.done.resize(n);
  st.actions.resize(static_cast<size_t>(A) * 2);
  return st;
}

// The stage's learning rates in this epoch: its scale, optionally annealed linearly to 0 (CleanRL's anneal_lr).
void SetLearningRates(Run& run, const StageParams& stage, int epoch) {
  const PolicyConfig& pc = run.pc;
  const bool anneal = stage.anneal_lr.value_or(pc.training.anneal_lr);
  const double frac = stage.lr_scale * (anneal ? 1.0 - static_cast<double>(epoch) / stage.epochs : 1.0);
  static_cast<torch::optim::AdamOptions&>(run.optimizer->param_groups()[0].options()).lr(pc.lr_actor() * frac);
  static_cast<torch::optim::AdamOptions&>(run.optimizer->param_groups()[1].options()).lr(pc.lr_critic() * frac);
}

// ---- one epoch: collect, advantages, update ----

// T steps in every world, one batched forward per step; actions drawn from the Gaussian policy.
RolloutSums Collect(Run& run, StageRun& st) {
  torch::NoGradGuard no_grad;
  RolloutEnv& env = *st.env;
  const int A = st.A, T = run.pc.training.rollout_steps, D = static_cast<int>(st.obs.size(2));
  const torch::Tensor std_t = run.net->log_std.exp();
  const float std0 = std_t[0].item<float>(), std1 = std_t[1].item<float>();
  const float ls0 = run.net->log_std[0].item<float>(), ls1 = run.net->log_std[1].item<float>();
  RolloutSums sums;
  for (int t = 0; t < T; ++t) {
    std::memcpy(st.obs[t].data_ptr<float>(), env.obs().data(), sizeof(float) * A * D);
    auto [mean, value] = run.net->Forward(st.obs[t]);
    const float* mp = mean.data_ptr<float>();
    const float* vp = value.data_ptr<float>();
    float* ap = st.act[t].data_ptr<float>();
    float* lp = st.logp[t].data_ptr<float>();
    for (int a = 0; a < A; ++a) {
      const float n0 = st.normal(run.rng), n1 = st.normal(run.rng);
      ap[2 * a] = st.actions[2 * a] = mp[2 * a] + std0 * n0;
      ap[2 * a + 1] = st.actions[2 * a + 1] = mp[2 * a + 1] + std1 * n1;
      // log N(a; mean, std) summed over the two components.
      lp[a] = -0.5f * (n0 * n0 + n1 * n1) - ls0 - ls1 - static_cast<float>(kLog2Pi);
      st.values[t * A + a] = vp[a];
      st.valid[t * A + a] = env.active()[a];
    }
    env.Step(st.actions, st.step_rewards, st.step_dones);
    for (int a = 0; a < A; ++a) {
      st.rewards[t * A + a] = st.step_rewards[a] * static_cast<float>(run.pc.training.reward_scale);
      st.done[t * A + a] = st.step_dones[a];
      if (st.valid[t * A + a]) {
        sums.reward += st.step_rewards[a];
        ++sums.steps;
      }
    }
  }
  return sums;
}

// GAE over the rollout (a robot's episode ends with done; inactive steps contribute nothing), then the
// valid robot-steps as one batch. Adds the job's robot-steps to env_steps (a collective).
Batch Advantages(Run& run, const StageRun& st) {
  torch::NoGradGuard no_grad;
  const TrainingParams& hp = run.pc.training;
  const int A = st.A, T = hp.rollout_steps, D = static_cast<int>(st.obs.size(2));
  torch::Tensor next_obs = torch::from_blob(const_cast<float*>(st.env->obs().data()), {A, D}).clone();
  const torch::Tensor next_value = run.net->Value(next_obs);
  const float* nv = next_value.data_ptr<float>();
  std::vector<float> adv(static_cast<size_t>(T) * A, 0.0f), ret(static_cast<size_t>(T) * A, 0.0f);
  for (int a = 0; a < A; ++a) {
    float lastgae = 0.0f;
    for (int t = T - 1; t >= 0; --t) {
      const size_t k = static_cast<size_t>(t) * A + a;
      if (!st.valid[k]) {
        lastgae = 0.0f;
        continue;
      }
      const float next_v = t == T - 1 ? nv[a] : st.values[k + A];
      const float nonterminal = st.done[k] ? 0.0f : 1.0f;
      const float delta = st.rewards[k] + hp.gamma * next_v * nonterminal - st.values[k];
      lastgae = delta + hp.gamma * hp.gae_lambda * nonterminal * lastgae;
      adv[k] = lastgae;
      ret[k] = lastgae + st.values[k];
    }
  }
  std::vector<int64_t> idx;
  for (size_t k = 0; k < st.valid.size(); ++k)
    if (st.valid[k]) idx.push_back(static_cast<int64_t>(k));
  run.env_steps += dist::SumToAll(static_cast<long long>(idx.size()));
  const torch::Tensor sel = torch::tensor(idx, torch::kInt64);
  Batch b;
  b.obs = st.obs.reshape({T * A, D}).index_select(0, sel);
  b.act = st.act.reshape({T * A, 2}).index_select(0, sel);
  b.logp = st.logp.reshape({T * A}).index_select(0, sel);
  b.adv = torch::from_blob(adv.data(), {T * A}).index_select(0, sel);
  b.ret = torch::from_blob(ret.data(), {T * A}).index_select(0, sel);
  b.val = torch::from_blob(const_cast<float*>(st.values.data()), {T * A}).index_select(0, sel);
  return b;
}

// The clipped PPO objective on one minibatch, with its approx-KL and share of clipped ratios.
struct MinibatchLoss {
  torch::Tensor pg, v, entropy, total;
  double kl = 0, clip_frac = 0;
};
MinibatchLoss Loss(Run& run, const Batch& b, const torch::Tensor& mb) {
  const TrainingParams& hp = run.pc.training;
  MinibatchLoss l;
  auto [mean, value] = run.net->Forward(b.obs.index_select(0, mb));
  const torch::Tensor act = b.act.index_select(0, mb);
  const torch::Tensor log_std = run.net->log_std;
  const torch::Tensor z = (act - mean) / log_std.exp();
  const torch::Tensor newlogp = (-0.5 * z * z - log_std).sum(1) - kLog2Pi;
  const torch::Tensor logratio = newlogp - b.logp.index_select(0, mb);
  const torch::Tensor ratio = logratio.exp();
  {
    torch::NoGradGuard ng;
    l.kl = ((ratio - 1) - logratio).mean().item<double>();
    l.clip_frac = ((ratio - 1.0).abs() > hp.clip_coef).to(torch::kFloat32).mean().item<double>();
  }
  torch::Tensor mb_adv = b.adv.index_select(0, mb);
  if (hp.norm_adv) mb_adv = (mb_adv - mb_adv.mean()) / (mb_adv.std() + 1e-8);
  const torch::Tensor pg1 = -mb_adv * ratio;
  const torch::Tensor pg2 = -mb_adv * torch::clamp(ratio, 1 - hp.clip_coef, 1 + hp.clip_coef);
  l.pg = torch::max(pg1, pg2).mean();
  l.v = 0.5 * (value - b.ret.index_select(0, mb)).pow(2).mean();
  l.entropy = (log_std + 0.5 * (1.0 + kLog2Pi)).sum();  // state-independent
  l.total = l.pg - hp.ent_coef * l.entropy + hp.vf_coef * l.v;
  return l;
}

// The stage's update epochs of shuffled minibatch steps, stopped early once approx-KL exceeds target_kl.
// Every rank runs the same number of minibatches (the fewest of any rank), as gradients meet.
UpdateSums Update(Run& run, const StageParams& stage, const Batch& b) {
  torch::AutoGradMode grad(true);
  const TrainingParams& hp = run.pc.training;
  const int64_t N = b.obs.size(0);
  const int64_t mb_size = std::max<int64_t>(1, N / hp.minibatches);
  const int64_t n_mb_epoch = dist::MinToAll(N / mb_size), n_min = dist::MinToAll(N);
  std::vector<int64_t> perm(N);
  UpdateSums u;
  const int update_epochs = run.pc.stage_update_epochs(stage);
  for (int ue = 0; ue < update_epochs && n_min > 1; ++ue) {
    std::iota(perm.begin(), perm.end(), 0);
    std::shuffle(perm.begin(), perm.end(), run.rng);
    double kl_sum = 0;
    int kl_n = 0;
    for (int64_t m = 0, start = 0; m < n_mb_epoch; ++m, start += mb_size) {
      const torch::Tensor mb = torch::tensor(std::vector<int64_t>(perm.begin() + start, perm.begin() + start + mb_size));
      const MinibatchLoss l = Loss(run, b, mb);
      kl_sum += l.kl;
      ++kl_n;
      u.clip += l.clip_frac;
      run.optimizer->zero_grad();
      l.total.backward();
      if (dist::Active()) AverageGradients(run.net, run.ranks);
      // Actor and critic clipped separately, so a large value gradient cannot shrink the policy's.
      torch::nn::utils::clip_grad_norm_(run.actor_params, hp.max_grad_norm);
      torch::nn::utils::clip_grad_norm_(run.critic_params, hp.max_grad_norm);
      run.optimizer->step();
      u.pg += l.pg.item<double>();
      u.v += l.v.item<double>();
      u.entropy += l.entropy.item<double>();
      ++u.minibatches;
    }
    u.kl_last = kl_n ? kl_sum / kl_n : 0.0;
    if (dist::Active()) u.kl_last = dist::SumToAll(u.kl_last) / run.ranks;  // every rank stops at the same epoch
    if (hp.target_kl > 0 && u.kl_last > hp.target_kl) break;  // KL early stop
  }
  return u;
}

// Collect → Advantages → Update, and the epoch's statistics (train.csv's row but for total_epochs and
// the evaluation).
EpochStats TrainEpoch(Run& run, StageRun& st, int epoch) {
  EpochStats s;
  s.stage = st.index;
  s.stage_name = st.params->name;
  s.stage_epochs = st.params->epochs;
  s.epoch = epoch;
  const Clock::time_point t_roll = Clock::now();
  const RolloutSums sums = Collect(run, st);
  const Batch b = Advantages(run, st);
  s.rollout_s = SecondsSince(t_roll);
  const Clock::time_point t_upd = Clock::now();
  const UpdateSums u = Update(run, *st.params, b);
  s.update_s = SecondsSince(t_upd);
  s.env_steps = run.env_steps;
  s.wall_s = SecondsSince(run.t0);
  s.mean_reward = sums.steps ? sums.reward / sums.steps : 0.0;
  const EpisodeStats es = st.env->TakeStats();
  s.episodes = es.episodes;
  s.episode_return = es.robots ? es.return_sum / es.robots : std::nan("");
  s.train_success = es.episodes ? static_cast<double>(es.successes) / es.episodes : std::nan("");
  s.arrive_frac = es.robots ? static_cast<double>(es.arrived) / es.robots : std::nan("");
  s.collide_frac = es.robots ? static_cast<double>(es.collided) / es.robots : std::nan("");
  if (u.minibatches) {
    s.pg_loss = u.pg / u.minibatches;
    s.v_loss = u.v / u.minibatches;
    s.entropy = u.entropy / u.minibatches;
  }
  s.approx_kl = u.kl_last;
  s.clip_frac = u.minibatches ? u.clip / u.minibatches : 0.0;
  torch::NoGradGuard ng;
  const double var_y = b.ret.var().item<double>();
  s.explained_var = var_y > 0 ? 1.0 - (b.ret - b.val).var().item<double>() / var_y : std::nan("");
  return s;
}

// ---- after an epoch: evaluate, log, checkpoint ----

// Every eval_every epochs and at the stage's end (sharded over the ranks): the success rate of the
// actor's mean action on the stage's evaluation scenario; a new best writes best-<stage>.pt.
void EvaluateEpoch(Run& run, const StageRun& st, int epoch, EpochStats& s) {
  const TrainingParams& hp = run.pc.training;
  const StageParams& stage = *st.params;
  const bool stage_end = epoch + 1 == stage.epochs;
  if (!((hp.eval_every > 0 && (epoch + 1) % hp.eval_every == 0) || stage_end)) return;
  s.eval_success = stage.mujoco() ? EvaluateInEnv(run.net, run.opt.mujoco_env, run.pc, stage, hp.eval_trials, run.opt.threads)
                                  : Evaluate(run.net, run.pc, stage, hp.eval_trials, run.opt.threads).success_rate;
  if (!(s.eval_success >= run.best)) return;
  run.best = s.eval_success;
  if (run.root)
    SaveCheckpoint((std::filesystem::path(run.opt.out_dir) / ("best-" + stage.name + ".pt")).string(), run.net,
                   MakeMeta(run, st.index, epoch + 1, run.best));
}

// Rank 0: the epoch's train.csv row and progress line.
void Log(Run& run, const EpochStats& s) {
  WriteTrainCsvRow(run.csv, s);
  run.csv.flush();
  if (run.opt.quiet) return;
  WriteTrainProgress(std::cerr, s);
  std::cerr << std::endl;
}

// Rank 0: last.pt (every checkpoint_every epochs, at the stage's end and where the run stops; its
// sidecar holds every rank's RNG state) and <stage>.pt at the stage's end. A new stage starts with its
// own best; the next stage resumes at epoch 0.
void Checkpoint(Run& run, const StageRun& st, int epoch, bool save_last, const std::vector<std::string>& rank_rngs) {
  const bool stage_end = epoch + 1 == st.params->epochs;
  const int next_stage = stage_end ? st.index + 1 : st.index, next_epoch = stage_end ? 0 : epoch + 1;
  if (save_last) {
    CheckpointMeta meta = MakeMeta(run, next_stage, next_epoch, stage_end ? -1.0 : run.best);
    meta.rank_rng_states = rank_rngs;
    // Mid-stage, the worlds go with it (one process only: under mpirun each rank has its own).
    std::string env_state;
    const bool with_env = !stage_end && !dist::Active() && st.env->SaveState(env_state);
    SaveCheckpoint(run.last_path, run.net, meta, run.optimizer.get(), with_env ? &env_state : nullptr);
  }
  if (stage_end) {
    SaveCheckpoint((std::filesystem::path(run.opt.out_dir) / (st.params->name + ".pt")).string(), run.net,
                   MakeMeta(run, next_stage, 0, run.best));
    if (!st.last) run.best = -1.0;
  }
}

// The end of an epoch on every rank: the collectives of a checkpoint, then (rank 0) the log and the
// checkpoints. True when --stop-after stops the run here (last.pt written; --resume goes on from it).
bool EndEpoch(Run& run, const StageRun& st, int epoch, const EpochStats& s) {
  const TrainOptions& opt = run.opt;
  const bool stage_end = epoch + 1 == st.params->epochs;
  ++run.epochs_this_run;
  const bool stop_here = opt.stop_after_epochs > 0 && run.epochs_this_run >= opt.stop_after_epochs;
  const bool stops = stop_here && !(stage_end && st.last);
  const bool save_last = (epoch + 1) % run.pc.training.checkpoint_every == 0 || stage_end || stop_here;
  const std::vector<std::string> rank_rngs =
      save_last && dist::Active() ? dist::AllGather(RngState(run.rng)) : std::vector<std::string>{};
  if (save_last && dist::Active()) CheckRanksAgree(run.net, run.total_epochs);
  if (run.root) {  // the other ranks stop with rank 0
    Log(run, s);
    Checkpoint(run, st, epoch, save_last, rank_rngs);
    if (stops && !opt.quiet)
      std::cerr << "[train] stopped after " << run.epochs_this_run << " epochs as asked; --resume goes on from "
                << run.last_path << std::endl;
  }
  if (stops) {
    run.result.final_checkpoint = run.last_path;
    run.result.stopped_early = true;
  }
  return stops;
}

// After the last stage: the ranks' parameters compared, final.pt.
TrainResult Finish(Run& run) {
  const std::string final_path = (std::filesystem::path(run.opt.out_dir) / "final.pt").string();
  if (dist::Active()) {
    CheckRanksAgree(run.net, run.total_epochs);
    if (run.root && !run.opt.quiet)
      std::cerr << "[train] parameters bit-identical on " << run.ranks << " ranks (sha256 "
                << ParameterHash(run.net).substr(0, 16) << ")" << std::endl;
  }
  if (run.root) SaveCheckpoint(final_path, run.net, MakeMeta(run, static_cast<int>(run.pc.stages.size()), 0, run.best));
  run.result.final_checkpoint = final_path;
  return std::move(run.result);
}

}  // namespace

TrainResult RunTraining(const TrainOptions& opt) {
  Run run(opt);
  CheckInputs(run);
  InitNetwork(run);
  Resume(run);
  InitOptimizer(run);
  OpenLog(run);
  run.result.best_success = run.best;
  run.t0 = Clock::now();
  for (int si = run.start_stage; si < static_cast<int>(run.pc.stages.size()); ++si) {
    StageRun st = BeginStage(run, si);
    for (int epoch = (si == run.start_stage ? run.start_epoch : 0); epoch < st.params->epochs; ++epoch) {
      SetLearningRates(run, *st.params, epoch);
      EpochStats s = TrainEpoch(run, st, epoch);
      s.total_epochs = ++run.total_epochs;
      EvaluateEpoch(run, st, epoch, s);
      run.result.epochs.push_back(s);
      run.result.best_success = run.best;
      if (EndEpoch(run, st, epoch, s)) return std::move(run.result);
    }
  }
  return Finish(run);
}

}  // namespace swarmnav
