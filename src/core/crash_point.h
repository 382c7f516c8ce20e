// Crash points for kill tests: instants inside multi-step writes where a test can end the process as a
// power cut or SIGKILL would, deterministically instead of by chance.
//
//   SWARMNAV_CRASH_AT=<name>[:<n>]   the n-th pass (default 1) through CrashPoint("<name>") raises SIGKILL
//
// Unset (every normal run), CrashPoint is one comparison. Names in use: "commit.temporaries",
// "commit.journal", "commit.rename" (WriteFilesAtomic, eval/report.cc); "eval.trial" (after each trial a
// process finishes, RunEvaluation); "video.frame" (after each frame a Recorder writes); "checkpoint.prev_link", "checkpoint.prev",
// "checkpoint.opt", "checkpoint.env", "checkpoint.pt", "checkpoint.sidecar" (SaveCheckpoint, policy/network.cc).
#pragma once

namespace swarmnav {

void CrashPoint(const char* name);

}  // namespace swarmnav
