// swarmnav train: PPO over the staged curriculum of Sec. IV-F (PPO and libtorch are in the module
// libswarmnav_train.so, loaded here: policy/training_module.h). swarmnav import-rl-rvo: RL-RVO's
// authors' published policy as our checkpoint (policy/import_rl_rvo.h; also in the module, as it writes
// the checkpoint with libtorch).
#include <cstdio>
#include <filesystem>
#include <memory>

#include "cli/command.h"
#include "cli/planner_choice.h"
#include "core/config.h"
#include "core/input_file.h"
#include "policy/training_module.h"
#if defined(SWARMNAV_ROLLOUT_LAYER)
#include "plugin/mujoco_vec_env.h"  // stages with backend: mujoco
#endif

namespace swarmnav::cli {
namespace {

std::string GitCommit() {
  const std::string cmd = std::string("git -C \"") + SWARMNAV_SOURCE_DIR + "\" rev-parse HEAD 2>/dev/null";
  std::string out;
  if (FILE* p = popen(cmd.c_str(), "r")) {
    char buf[128];
    while (fgets(buf, sizeof buf, p)) out += buf;
    pclose(p);
  }
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  return out.size() == 40 ? out : "unknown";
}

SWARMNAV_COMMAND("train", "Train the SwarmNav (or RL-RVO) policy with PPO and the staged curriculum", [](CLI::App& sub) {
  auto o = std::make_shared<TrainOptions>();
  o->config_path = "models/configs/swarmnav.yaml";
  sub.add_option("--config", o->config_path, "YAML config (table_i, world, network, training, stages)")
      ->capture_default_str();
  sub.add_option("--out", o->out_dir, "output directory (train.csv, last.pt, best-<stage>.pt, final.pt)")->required();
  sub.add_option("--seed", o->seed, "training seed")->capture_default_str()->transform(::swarmnav::cli::SeedDigits());
  auto* resume = sub.add_flag("--resume", o->resume, "continue from <out>/last.pt");
  sub.add_option("--init", o->init_checkpoint,
                 "start from this checkpoint's weights (fine-tuning: the config's stages from stage 1, fresh optimiser)")
      ->excludes(resume);
  sub.add_option("--threads", o->threads, "torch and evaluation threads")->capture_default_str();
  sub.add_flag("--quiet", o->quiet, "no per-epoch progress on stderr");
  sub.add_option("--stop-after", o->stop_after_epochs,
                 "stop after this many epochs, last.pt written (--resume goes on exactly from there)")
      ->check(CLI::Range(1, 100000000));
  sub.add_flag("--force", o->force, "start a new run in an --out that already holds one (its files are overwritten)")
      ->excludes(resume);
  return [o] {
    TrainOptions opt = *o;
    const auto lock = LockOutput(opt.out_dir, "--out", false);  // one run per --out at a time
    // A finished or killed run is not silently trained over (issue #19): continue it or say so.
    if (!opt.resume && !opt.force && std::filesystem::exists(std::filesystem::path(opt.out_dir) / "last.pt"))
      throw InputError(opt.out_dir + ": already holds a training run (last.pt): --resume continues it, --force starts over");
    opt.config_path = ResolveDataPath(opt.config_path);
    if (!opt.init_checkpoint.empty()) opt.init_checkpoint = ResolveDataPath(opt.init_checkpoint);
    opt.commit = GitCommit();
#if defined(SWARMNAV_ROLLOUT_LAYER)
    opt.mujoco_env = MakeMujocoVecEnv;
#endif
    const TrainResult r = RunTrainingModule(opt);
    const EpochStats* last = r.epochs.empty() ? nullptr : &r.epochs.back();
    std::printf("checkpoint=%s epochs=%zu best_eval_success=%.3f%s", r.final_checkpoint.c_str(), r.epochs.size(),
                r.best_success, r.stopped_early ? " stopped_early=1" : "");
    if (last) std::printf(" wall_s=%.1f env_steps=%lld", last->wall_s, last->env_steps);
    std::printf("\n");
    return 0;
  };
});

SWARMNAV_COMMAND("import-rl-rvo", "Convert RL-RVO's authors' published policy (their torch.save .pt) into a SwarmNav checkpoint",
                 [](CLI::App& sub) {
  auto o = std::make_shared<ImportRlRvoOptions>();
  o->config_path = "models/configs/rl_rvo_authors.yaml";
  sub.add_option("input", o->input, "their checkpoint (rl_rvo_nav/pre_trained_model/pre_trained/pre_train.pt)")->required();
  sub.add_option("-o,--out", o->output, "our checkpoint to write (and its sidecar <out>.json)")->required();
  sub.add_option("--config", o->config_path, "config describing their setup (observation, network, table_i)")
      ->capture_default_str();
  sub.add_option("--source", o->imported_from, "where the input came from (repository, commit, path), recorded in the sidecar");
  return [o] {
    ImportRlRvoOptions opt = *o;
    CheckInputFile(opt.input, "checkpoint file", std::size_t{1} << 30);
    // The output is checked (core/output_file.h) and its directory made before libtorch writes it.
    RefuseInputAsOutput(opt.output, "-o", {{"input", opt.input}});
    ResolveOutput(opt.output, "-o");
    ResolveOutput(opt.output + ".json", "-o");
    const auto lock = LockOutput(opt.output, "-o");
    const std::string parent = std::filesystem::path(opt.output).parent_path().string();
    if (!parent.empty()) {
      std::error_code ec;
      std::filesystem::create_directories(parent, ec);
      if (ec) throw InputError("-o: " + opt.output + ": cannot create its directory (" + ec.message() + ")");
    }
    opt.config_path = ResolveDataPath(opt.config_path);
    opt.commit = GitCommit();
    opt.imported_from = (o->imported_from.empty() ? opt.input : o->imported_from) + "; converted by: swarmnav import-rl-rvo " +
                        opt.input + " -o " + opt.output + " --config " + o->config_path;
    ImportRlRvoModule(opt);
    std::printf("checkpoint=%s\n", opt.output.c_str());
    return 0;
  };
});

}  // namespace
}  // namespace swarmnav::cli
