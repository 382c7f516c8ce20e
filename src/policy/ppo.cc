// PPO for the shared SwarmNav actor-critic, CleanRL style: read it top to bottom.
//   for each stage of the curriculum (Sec. IV-F):
//     for each epoch: roll out `rollout_steps` steps in `envs` worlds (all robots, one batched forward per
//     step) -> GAE -> `update_epochs` passes of clipped-objective minibatch updates (KL early stop) ->
//     CSV row, progress line, periodic evaluation and checkpoints.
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

// train.csv's columns are declared once, with their meaning, in eval/output_schema.cc.
constexpr const char* kTrainCsv = "swarmnav.train.csv";

}  // namespace

TrainResult RunTraining(const TrainOptions& opt) {
  const PolicyConfig pc = LoadPolicyConfig(opt.config_path);
  // Data-parallel PPO under mpirun (dist/job.h): every rank collects in its own worlds, gradients are
  // averaged each minibatch, parameters start from rank 0's; only rank 0 evaluates, logs and writes.
  // This collective also keeps rank 0 from writing before every rank has checked its inputs.
  dist::RequireSame(Sha256File(opt.config_path), "the config file " + opt.config_path);
  const bool root = dist::IsRoot();
  const int ranks = dist::Size();
  const TrainingParams& hp = pc.training;
  const TableI& table = pc.base.table;
  if (opt.threads < 1) throw InputError("--threads: must be >= 1");
  for (size_t k = 0; k < pc.stages.size(); ++k) {
    if (!pc.stages[k].mujoco()) continue;
    if (!opt.mujoco_env)
      throw InputError(opt.config_path + ": stages[" + std::to_string(k) +
                       "].backend: mujoco needs a build with the MuJoCo plugin (this trainer has none)");
    const StageParams& st = pc.stages[k];
    opt.mujoco_env(pc, st, {static_cast<int>(st.scenes.size()), 0, 1, 0});  // refuses a bad scene or key now
  }
  LimitBlasThreads();
  torch::set_num_threads(opt.threads);
  torch::manual_seed(opt.seed);
  namespace fs = std::filesystem;
  const std::string last_path = (fs::path(opt.out_dir) / "last.pt").string();

  // ---- network, optimiser (two learning rates: l_a for encoder + actor, l_v for the critic) ----
  // Rank 0 draws from the run seed (a one-process run is unchanged); rank r from a seed derived from it.
  std::mt19937_64 rng(dist::Rank() == 0 ? opt.seed : TrialSeed(opt.seed, dist::Rank()));
  int start_stage = 0, start_epoch = 0, total_epochs = 0;
  long long env_steps = 0;
  double best = -1.0;
  ActorCritic net(pc.network, kSelfDim, kSurDim, table.m);
  if (!opt.init_checkpoint.empty()) {
    if (opt.resume) throw InputError("--init " + opt.init_checkpoint + " and --resume exclude each other");
    CheckpointMeta meta;
    net = LoadCheckpoint(opt.init_checkpoint, &meta);
    CheckLayout(meta, table, opt.init_checkpoint);
    const NetworkParams& n = meta.network;
    if (n.gru_hidden != pc.network.gru_hidden || n.actor_hidden != pc.network.actor_hidden ||
        n.critic_hidden != pc.network.critic_hidden)
      throw InputError(SidecarPath(opt.init_checkpoint) + ": network: sizes differ from " + opt.config_path +
                       "'s network section");
  }
  std::string resume_path = last_path;
  std::string resume_env_state;
  if (opt.resume) {
    resume_path = ResumeCheckpoint(last_path);
    CheckpointMeta meta;
    net = LoadCheckpoint(resume_path, &meta);
    CheckLayout(meta, table, resume_path);
    start_stage = meta.stage;
    start_epoch = meta.stage_epoch;
    total_epochs = meta.total_epochs;
    env_steps = meta.env_steps;
    best = meta.best_success;
    if (meta.world_size != ranks)
      throw InputError(SidecarPath(last_path) + ": trainer.world_size: the run was trained on " +
                       std::to_string(meta.world_size) + " rank(s); resume it with the same number (now " +
                       std::to_string(ranks) + ")");
    std::istringstream is(ranks > 1 && !meta.rank_rng_states.empty() ? meta.rank_rng_states[dist::Rank()] : meta.rng_state);
    is >> rng;
    if (!is) throw InputError(SidecarPath(last_path) + ": trainer.rng_state: unreadable");
    // Mid-stage: the worlds as they were (one-process runs of the 2-D back-end save them), so the run goes
    // on exactly; without them the stage's episodes start afresh from a new environment.
    if (start_epoch > 0) resume_env_state = LoadEnvState(resume_path);
  }
  if (dist::Active()) {
    BroadcastParameters(net);
    int64_t n = 0;
    for (const torch::Tensor& p : net->parameters()) n += p.numel();
    if (root && !opt.quiet)
      std::cerr << "[train] data-parallel PPO on " << ranks << " ranks: " << n << " parameters, a " << 4 * n
                << "-byte gradient summed on rank 0 and broadcast per minibatch" << std::endl;
  }
  std::vector<torch::optim::OptimizerParamGroup> groups;
  groups.emplace_back(ActorParameters(net), std::make_unique<torch::optim::AdamOptions>(
                                                torch::optim::AdamOptions(pc.lr_actor()).eps(1e-5)));
  groups.emplace_back(CriticParameters(net), std::make_unique<torch::optim::AdamOptions>(
                                                 torch::optim::AdamOptions(pc.lr_critic()).eps(1e-5)));
  torch::optim::Adam optimizer(groups, torch::optim::AdamOptions(pc.lr_actor()).eps(1e-5));
  // A resume at the start of a stage that resets the optimiser needs no saved optimiser state.
  const bool resume_into_reset = start_epoch == 0 && start_stage < static_cast<int>(pc.stages.size()) &&
                                 pc.stages[start_stage].reset_optimizer;
  if (opt.resume && !resume_into_reset) LoadOptimizer(resume_path, optimizer);
  const std::vector<torch::Tensor> actor_params = ActorParameters(net), critic_params = CriticParameters(net);

  const std::string csv_path = (fs::path(opt.out_dir) / "train.csv").string();
  std::ofstream csv;
  if (root) {
    std::error_code dir_error;
    fs::create_directories(opt.out_dir, dir_error);  // only once the inputs have been read and checked
    if (dir_error) throw InputError("--out " + opt.out_dir + ": cannot create the directory (" + dir_error.message() + ")");
    const bool new_csv = !opt.resume || !fs::exists(csv_path);
    // On --resume the log keeps the header and the epochs the checkpoint holds (rows written after it,
    // before a kill, are dropped: the resumed run writes them again).
    if (!new_csv) TruncateLog(csv_path, total_epochs);
    csv.open(csv_path, new_csv ? std::ios::trunc : std::ios::app);
    if (!csv) throw InputError(csv_path + ": cannot write");
    if (new_csv) csv << CsvSchemaLine(kTrainCsv) << CsvHeader(kTrainCsv);
  }

  TrainResult result;
  result.best_success = best;
  int epochs_this_run = 0;
  const auto t0 = std::chrono::steady_clock::now();
  const int D = kSelfDim + table.m * kSurDim;
  const int T = hp.rollout_steps;

  for (int si = start_stage; si < static_cast<int>(pc.stages.size()); ++si) {
    const StageParams& stage = pc.stages[si];
    const bool last_stage = si + 1 == static_cast<int>(pc.stages.size());
    // The environment's seed is drawn at the stage's start; a mid-stage resume with the saved worlds draws
    // nothing (the trainer's RNG was saved after that draw) and puts the worlds back instead.
    const bool restore_env = si == start_stage && start_epoch > 0 && !resume_env_state.empty();
    const std::unique_ptr<RolloutEnv> env_ptr = MakeEnv(pc, stage, opt, restore_env ? 0 : rng());
    RolloutEnv& env = *env_ptr;
    if (restore_env) {
      try {
        env.LoadState(resume_env_state);
      } catch (const std::runtime_error& e) {
        throw InputError(resume_path + ".env: " + e.what());
      }
    }
    const bool stage_starts = !(si == start_stage && start_epoch > 0);  // not a mid-stage resume
    if (stage.reset_optimizer && stage_starts) optimizer.state().clear();
    if (stage.log_std && stage_starts) {
      torch::NoGradGuard no_grad;
      net->log_std.fill_(*stage.log_std);
    }
    const int A = env.slots();
    torch::Tensor obs_buf = torch::zeros({T, A, D});
    torch::Tensor act_buf = torch::zeros({T, A, 2});
    torch::Tensor logp_buf = torch::zeros({T, A});
    std::vector<float> values(static_cast<size_t>(T) * A), rewards_buf(static_cast<size_t>(T) * A);
    std::vector<uint8_t> valid(static_cast<size_t>(T) * A), done_buf(static_cast<size_t>(T) * A);
    std::vector<float> rewards, actions(static_cast<size_t>(A) * 2);
    std::vector<uint8_t> dones;
    std::normal_distribution<float> normal(0.0f, 1.0f);

    for (int epoch = (si == start_stage ? start_epoch : 0); epoch < stage.epochs; ++epoch) {
      // ---- learning rates: the stage's scale, optionally annealed linearly to 0 (CleanRL's anneal_lr) ----
      {
        const bool anneal = stage.anneal_lr.value_or(hp.anneal_lr);
        const double frac = stage.lr_scale * (anneal ? 1.0 - static_cast<double>(epoch) / stage.epochs : 1.0);
        static_cast<torch::optim::AdamOptions&>(optimizer.param_groups()[0].options()).lr(pc.lr_actor() * frac);
        static_cast<torch::optim::AdamOptions&>(optimizer.param_groups()[1].options()).lr(pc.lr_critic() * frac);
      }
      // ---- rollout ----
      const auto t_roll = std::chrono::steady_clock::now();
      double rollout_s = 0;
      float reward_sum = 0.0f;
      long long valid_steps = 0;
      {
        torch::NoGradGuard no_grad;
        const torch::Tensor std_t = net->log_std.exp();
        const float std0 = std_t[0].item<float>(), std1 = std_t[1].item<float>();
        const float ls0 = net->log_std[0].item<float>(), ls1 = net->log_std[1].item<float>();
        for (int t = 0; t < T; ++t) {
          std::memcpy(obs_buf[t].data_ptr<float>(), env.obs().data(), sizeof(float) * A * D);
          auto [mean, value] = net->Forward(obs_buf[t]);
          const float* mp = mean.data_ptr<float>();
          const float* vp = value.data_ptr<float>();
          float* ap = act_buf[t].data_ptr<float>();
          float* lp = logp_buf[t].data_ptr<float>();
          for (int a = 0; a < A; ++a) {
            const float n0 = normal(rng), n1 = normal(rng);
            ap[2 * a] = actions[2 * a] = mp[2 * a] + std0 * n0;
            ap[2 * a + 1] = actions[2 * a + 1] = mp[2 * a + 1] + std1 * n1;
            // log N(a; mean, std) summed over the two components.
            lp[a] = -0.5f * (n0 * n0 + n1 * n1) - ls0 - ls1 - static_cast<float>(kLog2Pi);
            values[t * A + a] = vp[a];
            valid[t * A + a] = env.active()[a];
          }
          env.Step(actions, rewards, dones);
          for (int a = 0; a < A; ++a) {
            rewards_buf[t * A + a] = rewards[a] * static_cast<float>(hp.reward_scale);
            done_buf[t * A + a] = dones[a];
            if (valid[t * A + a]) {
              reward_sum += rewards[a];
              ++valid_steps;
            }
          }
        }
        // ---- GAE (a robot's episode ends with done; inactive steps contribute nothing) ----
        torch::Tensor next_obs = torch::from_blob(const_cast<float*>(env.obs().data()), {A, D}).clone();
        const torch::Tensor next_value = net->Value(next_obs);
        const float* nv = next_value.data_ptr<float>();
        std::vector<float> adv(static_cast<size_t>(T) * A, 0.0f), ret(static_cast<size_t>(T) * A, 0.0f);
        for (int a = 0; a < A; ++a) {
          float lastgae = 0.0f;
          for (int t = T - 1; t >= 0; --t) {
            const size_t k = static_cast<size_t>(t) * A + a;
            if (!valid[k]) {
              lastgae = 0.0f;
              continue;
            }
            const float next_v = t == T - 1 ? nv[a] : values[k + A];
            const float nonterminal = done_buf[k] ? 0.0f : 1.0f;
            const float delta = rewards_buf[k] + hp.gamma * next_v * nonterminal - values[k];
            lastgae = delta + hp.gamma * hp.gae_lambda * nonterminal * lastgae;
            adv[k] = lastgae;
            ret[k] = lastgae + values[k];
          }
        }
        // Keep only the valid robot-steps.
        std::vector<int64_t> idx;
        for (size_t k = 0; k < valid.size(); ++k)
          if (valid[k]) idx.push_back(static_cast<int64_t>(k));
        env_steps += dist::SumToAll(static_cast<long long>(idx.size()));  // the job's robot-steps
        const torch::Tensor sel = torch::tensor(idx, torch::kInt64);
        const torch::Tensor b_obs = obs_buf.reshape({T * A, D}).index_select(0, sel);
        const torch::Tensor b_act = act_buf.reshape({T * A, 2}).index_select(0, sel);
        const torch::Tensor b_logp = logp_buf.reshape({T * A}).index_select(0, sel);
        const torch::Tensor b_adv = torch::from_blob(adv.data(), {T * A}).index_select(0, sel);
        const torch::Tensor b_ret = torch::from_blob(ret.data(), {T * A}).index_select(0, sel);
        const torch::Tensor b_val = torch::from_blob(values.data(), {T * A}).index_select(0, sel);

        // ---- PPO update ----
        rollout_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_roll).count();
        const auto t_upd = std::chrono::steady_clock::now();
        torch::AutoGradMode grad(true);
        const int64_t N = b_obs.size(0);
        const int64_t mb_size = std::max<int64_t>(1, N / hp.minibatches);
        // Every rank runs the same number of minibatches (the fewest of any rank), as gradients meet.
        const int64_t n_mb_epoch = dist::MinToAll(N / mb_size), n_min = dist::MinToAll(N);
        std::vector<int64_t> perm(N);
        double pg_sum = 0, v_sum = 0, ent_sum = 0, kl_last = 0, clip_sum = 0;
        int n_mb = 0;
        const int update_epochs = pc.stage_update_epochs(stage);
        for (int ue = 0; ue < update_epochs && n_min > 1; ++ue) {
          std::iota(perm.begin(), perm.end(), 0);
          std::shuffle(perm.begin(), perm.end(), rng);
          double kl_sum = 0;
          int kl_n = 0;
          for (int64_t m = 0, start = 0; m < n_mb_epoch; ++m, start += mb_size) {
            const torch::Tensor mb = torch::tensor(std::vector<int64_t>(perm.begin() + start, perm.begin() + start + mb_size));
            auto [mean, value] = net->Forward(b_obs.index_select(0, mb));
            const torch::Tensor act = b_act.index_select(0, mb);
            const torch::Tensor log_std = net->log_std;
            const torch::Tensor z = (act - mean) / log_std.exp();
            const torch::Tensor newlogp = (-0.5 * z * z - log_std).sum(1) - kLog2Pi;
            const torch::Tensor logratio = newlogp - b_logp.index_select(0, mb);
            const torch::Tensor ratio = logratio.exp();
            {
              torch::NoGradGuard ng;
              kl_sum += ((ratio - 1) - logratio).mean().item<double>();
              ++kl_n;
              clip_sum += ((ratio - 1.0).abs() > hp.clip_coef).to(torch::kFloat32).mean().item<double>();
            }
            torch::Tensor mb_adv = b_adv.index_select(0, mb);
            if (hp.norm_adv) mb_adv = (mb_adv - mb_adv.mean()) / (mb_adv.std() + 1e-8);
            // Clipped surrogate objective.
            const torch::Tensor pg1 = -mb_adv * ratio;
            const torch::Tensor pg2 = -mb_adv * torch::clamp(ratio, 1 - hp.clip_coef, 1 + hp.clip_coef);
            const torch::Tensor pg_loss = torch::max(pg1, pg2).mean();
            const torch::Tensor v_loss = 0.5 * (value - b_ret.index_select(0, mb)).pow(2).mean();
            const torch::Tensor entropy = (log_std + 0.5 * (1.0 + kLog2Pi)).sum();  // state-independent
            const torch::Tensor loss = pg_loss - hp.ent_coef * entropy + hp.vf_coef * v_loss;
            optimizer.zero_grad();
            loss.backward();
            if (dist::Active()) AverageGradients(net, ranks);
            // Actor and critic clipped separately, so a large value gradient cannot shrink the policy's.
            torch::nn::utils::clip_grad_norm_(actor_params, hp.max_grad_norm);
            torch::nn::utils::clip_grad_norm_(critic_params, hp.max_grad_norm);
            optimizer.step();
            pg_sum += pg_loss.item<double>();
            v_sum += v_loss.item<double>();
            ent_sum += entropy.item<double>();
            ++n_mb;
          }
          kl_last = kl_n ? kl_sum / kl_n : 0.0;
          if (dist::Active()) kl_last = dist::SumToAll(kl_last) / ranks;  // every rank stops at the same epoch
          if (hp.target_kl > 0 && kl_last > hp.target_kl) break;  // KL early stop
        }

        // ---- statistics, log, evaluation, checkpoints ----
        EpochStats s;
        s.rollout_s = rollout_s;
        s.update_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_upd).count();
        s.stage = si;
        s.epoch = epoch;
        s.env_steps = env_steps;
        s.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        s.mean_reward = valid_steps ? reward_sum / valid_steps : 0.0;
        const EpisodeStats es = env.TakeStats();
        s.episodes = es.episodes;
        s.episode_return = es.robots ? es.return_sum / es.robots : std::nan("");
        s.train_success = es.episodes ? static_cast<double>(es.successes) / es.episodes : std::nan("");
        s.arrive_frac = es.robots ? static_cast<double>(es.arrived) / es.robots : std::nan("");
        s.collide_frac = es.robots ? static_cast<double>(es.collided) / es.robots : std::nan("");
        if (n_mb) {
          s.pg_loss = pg_sum / n_mb;
          s.v_loss = v_sum / n_mb;
          s.entropy = ent_sum / n_mb;
        }
        s.approx_kl = kl_last;
        s.clip_frac = n_mb ? clip_sum / n_mb : 0.0;
        {
          torch::NoGradGuard ng;
          const double var_y = b_ret.var().item<double>();
          s.explained_var = var_y > 0 ? 1.0 - (b_ret - b_val).var().item<double>() / var_y : std::nan("");
        }
        ++total_epochs;
        const bool stage_end = epoch + 1 == stage.epochs;
        if ((hp.eval_every > 0 && (epoch + 1) % hp.eval_every == 0) || stage_end) {  // sharded over the ranks
          s.eval_success = stage.mujoco() ? EvaluateInEnv(net, opt.mujoco_env, pc, stage, hp.eval_trials, opt.threads)
                                          : Evaluate(net, pc, stage, hp.eval_trials, opt.threads).success_rate;
          if (s.eval_success >= best) {
            best = s.eval_success;
            if (root)
              SaveCheckpoint((fs::path(opt.out_dir) / ("best-" + stage.name + ".pt")).string(), net,
                           MakeMeta(pc, opt, si, epoch + 1, total_epochs, env_steps, best, rng));
          }
        }
        result.epochs.push_back(s);
        result.best_success = best;
        // last.pt's sidecar holds every rank's RNG state (a collective: every rank takes part).
        ++epochs_this_run;
        const bool stop_here = opt.stop_after_epochs > 0 && epochs_this_run >= opt.stop_after_epochs;
        const bool save_last = (epoch + 1) % hp.checkpoint_every == 0 || stage_end || stop_here;
        const std::vector<std::string> rank_rngs =
            save_last && dist::Active() ? dist::AllGather(RngState(rng)) : std::vector<std::string>{};
        if (save_last && dist::Active()) CheckRanksAgree(net, total_epochs);
        if (!root) {  // the other ranks stop with rank 0
          if (stop_here && !(stage_end && last_stage)) {
            result.final_checkpoint = last_path;
            result.stopped_early = true;
            return result;
          }
          continue;
        }
        csv << si << ',' << stage.name << ',' << epoch << ',' << total_epochs << ',' << s.env_steps << ','
            << s.wall_s << ',' << s.mean_reward << ',' << s.episode_return << ',' << s.episodes << ','
            << s.train_success << ',' << s.arrive_frac << ',' << s.collide_frac << ',' << s.pg_loss << ','
            << s.v_loss << ',' << s.entropy << ',' << s.approx_kl << ',' << s.clip_frac << ','
            << s.explained_var << ',' << s.rollout_s << ',' << s.update_s << ',';
        if (s.eval_success >= 0) csv << s.eval_success;
        else csv << "nan";
        csv << '\n';
        csv.flush();
        if (!opt.quiet) {
          char line[400];
          std::snprintf(line, sizeof line,
                        "[%s %4d/%d] %5.0fs steps %.2fM rew %+.3f ret %+6.2f ep %3d succ %.2f arr %.2f col %.2f | "
                        "pg %+.4f v %.3f kl %.4f ev %.2f | %.1fs+%.1fs",
                        stage.name.c_str(), epoch + 1, stage.epochs, s.wall_s, s.env_steps / 1e6, s.mean_reward,
                        s.episode_return, s.episodes, s.train_success, s.arrive_frac, s.collide_frac, s.pg_loss,
                        s.v_loss, s.approx_kl, s.explained_var, s.rollout_s, s.update_s);
          std::cerr << line;
          if (s.eval_success >= 0) std::cerr << " | eval success " << s.eval_success;
          std::cerr << std::endl;
        }
        // A new stage starts with its own best; the next stage resumes at epoch 0.
        const int next_stage = stage_end ? si + 1 : si, next_epoch = stage_end ? 0 : epoch + 1;
        const double best_to_save = stage_end ? -1.0 : best;
        if (save_last) {
          CheckpointMeta meta = MakeMeta(pc, opt, next_stage, next_epoch, total_epochs, env_steps, best_to_save, rng);
          meta.rank_rng_states = rank_rngs;
          // Mid-stage, the worlds go with it (one process only: under mpirun each rank has its own).
          std::string env_state;
          const bool with_env = !stage_end && !dist::Active() && env.SaveState(env_state);
          SaveCheckpoint(last_path, net, meta, &optimizer, with_env ? &env_state : nullptr);
        }
        if (stage_end) {
          SaveCheckpoint((fs::path(opt.out_dir) / (stage.name + ".pt")).string(), net,
                         MakeMeta(pc, opt, next_stage, 0, total_epochs, env_steps, best, rng));
          if (!last_stage) best = -1.0;
        }
        if (stop_here && !(stage_end && last_stage)) {
          if (!opt.quiet)
            std::cerr << "[train] stopped after " << epochs_this_run << " epochs as asked; --resume goes on from "
                      << last_path << std::endl;
          result.final_checkpoint = last_path;
          result.stopped_early = true;
          return result;
        }
      }
    }
  }
  const std::string final_path = (fs::path(opt.out_dir) / "final.pt").string();
  if (dist::Active()) {
    CheckRanksAgree(net, total_epochs);
    if (root && !opt.quiet)
      std::cerr << "[train] parameters bit-identical on " << ranks << " ranks (sha256 " << ParameterHash(net).substr(0, 16)
                << ")" << std::endl;
  }
  if (root)
    SaveCheckpoint(final_path, net,
                   MakeMeta(pc, opt, static_cast<int>(pc.stages.size()), 0, total_epochs, env_steps, best, rng));
  result.final_checkpoint = final_path;
  return result;
}

}  // namespace swarmnav
