#!/bin/bash
# Only training loads libtorch (src/policy/training_module.h): swarmnav and libswarmnav_mujoco.so do not
# link it; an eval and a MuJoCo rollout with the shipped policy never load it (the checkpoint is read by
# policy/torch_archive.h); `swarmnav train` loads the module libswarmnav_train.so and with it libtorch;
# a missing or broken module is exit 2 naming it, before anything is written.
# usage: train_module.sh SWARMNAV_BINARY SOURCE_DIR
set -u
sn=$1; root=$2
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT; cd "$work"
fail() { echo "FAIL: $*"; exit 1; }
lib=$(dirname "$sn")/../lib
ldd "$sn" | grep -q libtorch && fail "swarmnav links libtorch"
[ ! -e "$lib/libswarmnav_mujoco.so" ] || ! ldd "$lib/libswarmnav_mujoco.so" | grep -q libtorch || fail "the plugin links libtorch"
loaded() { grep -c "file=[^ ]*$1" "$2"; }  # LD_DEBUG=files lines of a library loaded
LD_DEBUG=files "$sn" eval --method swarmnav --trials 2 --robots 5 --map 5 --threads 1 --json e.json >/dev/null 2>e.log ||
  fail "eval with the shipped policy: $(grep -v ' file=\| calling \|^ *[0-9]*: *$' e.log | tail -3)"
[ "$(loaded libtorch e.log)" -eq 0 ] || fail "an eval with the policy loaded libtorch"
grep -q '"method": "swarmnav"' e.json || fail "no eval output"
if [ -e "$lib/libswarmnav_mujoco.so" ]; then
  LD_DEBUG=files "$sn" rollout "$root/models/scenes/real_circle_pedestrians.xml" --seconds 1 --seed 1 --out r >/dev/null 2>r.log ||
    fail "rollout with the shipped policy"
  [ "$(loaded libtorch r.log)" -eq 0 ] || fail "a rollout with the policy loaded libtorch"
fi
LD_DEBUG=files OPENBLAS_NUM_THREADS=1 "$sn" train --config "$root/tests/mpi/tiny_train.yaml" --out run --seed 2 --threads 1 --quiet >/dev/null 2>t.log ||
  fail "train: $(grep -v ' file=\| calling \|^ *[0-9]*: *$' t.log | tail -3)"
[ "$(loaded libswarmnav_train.so t.log)" -ge 1 ] && [ "$(loaded libtorch t.log)" -ge 1 ] || fail "train did not load the module and libtorch"
[ -e run/final.pt ] || fail "train wrote no final.pt"
# Started by its bare name through $PATH (the loader then names it "swarmnav"), from another directory:
# the module is found beside the binary's real location.
mkdir elsewhere
(cd elsewhere && PATH="$(cd "$(dirname "$sn")" && pwd):$PATH" OPENBLAS_NUM_THREADS=1 swarmnav train \
  --config "$root/tests/mpi/tiny_train.yaml" --out run --seed 2 --threads 1 --quiet >/dev/null 2>../p.log) ||
  fail "train found through \$PATH: $(tail -3 p.log)"
[ -e elsewhere/run/final.pt ] || fail "train through \$PATH wrote no final.pt"
out=$(SWARMNAV_TRAIN_MODULE=/nonexistent/libswarmnav_train.so "$sn" train --config "$root/tests/mpi/tiny_train.yaml" --out gone --seed 2 2>&1); rc=$?
[ "$rc" -eq 2 ] && grep -qF "training needs the module libswarmnav_train.so, which is not there (looked for /nonexistent/libswarmnav_train.so" <<<"$out" ||
  fail "missing module: rc $rc $out"
[ -e gone/last.pt ] || [ -e gone/train.csv ] && fail "a run without its module wrote files"
echo "not a library" > fake.so
out=$(SWARMNAV_TRAIN_MODULE=$PWD/fake.so "$sn" train --config "$root/tests/mpi/tiny_train.yaml" --out fake --seed 2 2>&1); rc=$?
[ "$rc" -eq 2 ] && grep -qF "fake.so: cannot load the training module" <<<"$out" || fail "broken module: rc $rc $out"
echo "ok"
