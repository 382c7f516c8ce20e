// The entry point of libswarmnav_train.so (training_module.h): RunTraining for the binary that loads
// it. Exceptions pass through to the caller (same compiler and C++ runtime on both sides).
#include "policy/import_rl_rvo.h"
#include "policy/trainer.h"

extern "C" __attribute__((visibility("default"))) void swarmnav_run_training(const swarmnav::TrainOptions* options,
                                                                            swarmnav::TrainResult* result) {
  *result = swarmnav::RunTraining(*options);
}

extern "C" __attribute__((visibility("default"))) void swarmnav_import_rl_rvo(const swarmnav::ImportRlRvoOptions* options) {
  swarmnav::ImportRlRvo(*options);
}
