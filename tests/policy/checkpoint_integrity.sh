#!/usr/bin/env bash
# checkpoint_integrity.sh SWARMNAV ROOT: a checkpoint's sidecar holds the SHA-256 of its .pt, .opt and
# (mid-stage) .env and the parameter shapes. A flipped byte, a sidecar claiming another network size, a recorded shape that
# differs, and a .pt beside the sidecar of an earlier write are each exit 2 naming the file; --resume
# after a cut-off write continues from last.pt.prev.
set -uo pipefail
sn=$1; root=$2
d=$(mktemp -d)
trap 'rm -rf "$d"' EXIT
cd "$d" || exit 1
export OPENBLAS_NUM_THREADS=1
fail() { echo "FAILED: $*"; exit 1; }
expect() {  # expect CODE PATTERN ARGS...
  local code=$1 pattern=$2; shift 2
  out=$("$sn" "$@" 2>&1); rc=$?
  [ "$rc" -eq "$code" ] || fail "expected exit $code, got $rc: $*: $out"
  grep -qF -- "$pattern" <<<"$out" || fail "missing '$pattern' in: $out"
}
ev=(eval --method swarmnav --robots 2 --map 4 --trials 1)
"$sn" train --config "$root/tests/mpi/tiny_train.yaml" --out run --seed 2 --threads 1 >/dev/null 2>&1 || fail "train"
grep -q '"pt_sha256"' run/last.pt.json && grep -q '"opt_sha256"' run/last.pt.json || fail "no hashes in the sidecar"
grep -q '"gru.weight_ih_l0": \[' run/final.pt.json || fail "no tensor shapes in the sidecar"
expect 0 "method=swarmnav" "${ev[@]}" --policy run/final.pt
# A sidecar without the weights' hash would vouch for any .pt beside it: refused, naming the field.
mkdir nohash
cp run/final.pt nohash/p.pt
sed '/"files": {/,/}/d' run/final.pt.json > nohash/p.pt.json
grep -q pt_sha256 nohash/p.pt.json && fail "the edit kept the hash"
expect 2 "nohash/p.pt.json: files.pt_sha256 is missing" "${ev[@]}" --policy nohash/p.pt
[ -e run/last.pt.prev ] && [ -e run/last.pt.prev.json ] && [ -e run/last.pt.prev.opt ] || fail "no previous checkpoint kept"

# Mid-stage (--stop-after 1 of a 4-epoch stage) the environment goes with last.pt, hashed; a flipped
# byte in it stops --resume (no whole last.pt.prev yet: the first checkpoint) with exit 2 naming it.
"$sn" train --config "$root/tests/mpi/tiny_train.yaml" --out piece --seed 2 --threads 1 --stop-after 1 >/dev/null 2>&1 ||
  fail "train --stop-after 1"
[ -e piece/last.pt.env ] && grep -q '"env_sha256"' piece/last.pt.json || fail "no environment state mid-stage"
printf '\x55\xaa' | dd of=piece/last.pt.env bs=1 seek=40 conv=notrunc 2>/dev/null
expect 2 "piece/last.pt: the checkpoint and its sidecar, optimizer or environment state do not match" \
  train --config "$root/tests/mpi/tiny_train.yaml" --out piece --seed 2 --threads 1 --resume

cp run/final.pt flip.pt; cp run/final.pt.json flip.pt.json
printf '\x55\xaa\x55\xaa' | dd of=flip.pt bs=1 seek=1500 conv=notrunc 2>/dev/null
expect 2 "flip.pt: its content does not match files.pt_sha256 in flip.pt.json" "${ev[@]}" --policy flip.pt

cp run/final.pt wide.pt
sed -e 's/"gru_hidden": 8/"gru_hidden": 16/' run/final.pt.json > wide.pt.json
sed -i '/"tensors": {/,/^  }/d' wide.pt.json
expect 2 "wide.pt: parameter gru.weight_ih_l0 has shape [24, 8], but the network section of wide.pt.json implies [48, 8]" \
  "${ev[@]}" --policy wide.pt

cp run/final.pt shape.pt
sed 's/"a1.bias": \[/"a1.bias": [99, /' run/final.pt.json > shape.pt.json
expect 2 "shape.pt.json: tensors: the recorded parameter shapes differ from shape.pt's" "${ev[@]}" --policy shape.pt

# Sidecar values outside what any trained policy has: refused, naming the field.
cp run/final.pt foo.pt; sed 's/"method": "swarmnav"/"method": "foo"/' run/final.pt.json > foo.pt.json
expect 2 "foo.pt.json: method: expected swarmnav, rl-rvo or rl-rvo-ours, got 'foo'" "${ev[@]}" --policy foo.pt
cp run/final.pt clip.pt; sed 's/"clip": 1.5/"clip": -1/' run/final.pt.json > clip.pt.json
expect 2 "clip.pt.json: action.clip: must be a finite number in (0, 100]" "${ev[@]}" --policy clip.pt

# A write cut off after the new .pt was renamed in, before its sidecar: the .pt no longer matches.
cp run/first.pt run/last.pt
expect 2 "run/last.pt: its content does not match files.pt_sha256" "${ev[@]}" --policy run/last.pt
expect 0 "resuming from run/last.pt.prev" train --config "$root/tests/mpi/tiny_train.yaml" --out run --seed 2 --threads 1 --resume
exit 0
