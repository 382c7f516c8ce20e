#!/usr/bin/env bash
# output_paths.sh SWARMNAV ROOT: how every output path is treated (core/output_file.h), one case per kind:
# a symlink is followed (the link stays a link, its target gets the file), a device is written in place
# (/dev/null stays a device; /dev/full is an error, exit 2), a directory given for a file is refused
# before anything is written (no file of the set, no journal, no directory left), an output that is an
# input is refused, a stale journal whose file became a directory is cleared with a message, and a
# filesystem error on a path read is exit 2 with the path.
set -uo pipefail
sn=$1; root=$2
d=$(mktemp -d)
trap 'rm -rf "$d"' EXIT
cd "$d" || exit 1
fail() { echo "FAILED: $*"; exit 1; }
quick=(--method orca --robots 4 --map 6 --trials 2 --seed 3)
# 1. A symlink: followed, kept.
mkdir real && ln -s real/target.json link.json
"$sn" eval "${quick[@]}" --json link.json >/dev/null 2>&1 || fail "eval --json link"
[ -L link.json ] || fail "the link was replaced"
grep -q '"schema": "swarmnav.eval"' real/target.json || fail "the link's target holds no eval JSON"
# A link to a link, and the same through a table's set of files.
ln -s link.json link2.json
"$sn" eval "${quick[@]}" --json link2.json --trace t.csv >/dev/null 2>&1 || fail "eval --json link2"
[ -L link2.json ] && [ -L link.json ] && [ -s t.csv ] || fail "link chain"
# 2. Devices: written in place.
"$sn" eval "${quick[@]}" --json /dev/null >/dev/null 2>&1 || fail "eval --json /dev/null"
[ -c /dev/null ] || fail "/dev/null is no longer a device"
if [ -c /dev/full ]; then
  out=$("$sn" eval "${quick[@]}" --json /dev/full 2>&1); rc=$?
  [ $rc -eq 2 ] && grep -q "/dev/full: write failed" <<<"$out" || fail "/dev/full: exit $rc: $out"
  [ -c /dev/full ] || fail "/dev/full is no longer a device"
fi
out=$("$sn" eval "${quick[@]}" --json /dev/stdout 2>/dev/null); rc=$?
[ $rc -eq 0 ] && grep -q '"schema": "swarmnav.eval"' <<<"$out" || fail "--json /dev/stdout: exit $rc"
# 3. A directory in a set: refused before anything is written.
mkdir somedir
out=$("$sn" eval "${quick[@]}" --json new/out.json --trace somedir 2>&1); rc=$?
[ $rc -eq 2 ] && grep -q "somedir: is a directory" <<<"$out" || fail "directory as --trace: exit $rc: $out"
[ ! -e new ] || fail "a refused set left new/ behind"
[ -z "$(ls -A somedir)" ] || fail "files in somedir"
[ -z "$(find . -name '.swarmnav-commit-*' -o -name '*.tmp')" ] || fail "a journal or temporary left: $(find . -name '*.tmp' -o -name '.swarmnav-commit-*')"
# A parent that is a file.
touch plain
out=$("$sn" eval "${quick[@]}" --json plain/x.json 2>&1); rc=$?
[ $rc -eq 2 ] && grep -q "plain is not a directory" <<<"$out" || fail "parent is a file: exit $rc: $out"
# The same file twice in one set.
out=$("$sn" eval "${quick[@]}" --json same.out --trace same.out 2>&1); rc=$?
[ $rc -eq 2 ] && grep -q "given for two outputs" <<<"$out" && [ ! -e same.out ] || fail "same file twice: exit $rc: $out"
# 4. An output that is the command's input.
cp "$root/models/cars/ackermann_car.urdf" car.urdf
out=$("$sn" urdf2mjcf car.urdf -o car.urdf 2>&1); rc=$?
[ $rc -eq 2 ] && grep -q -- "-o: car.urdf is the input given by urdf" <<<"$out" || fail "urdf2mjcf onto its input: exit $rc: $out"
cmp -s car.urdf "$root/models/cars/ackermann_car.urdf" || fail "the input was changed"
ln -s car.urdf car_link.urdf
out=$("$sn" urdf2mjcf car.urdf -o car_link.urdf 2>&1); rc=$?
[ $rc -eq 2 ] && grep -q "is the input given by urdf" <<<"$out" || fail "urdf2mjcf onto a link to its input: exit $rc: $out"
cp "$root/models/scenes/real_random.xml" s.xml 2>/dev/null && {
  out=$("$sn" regress record --scenes s.xml --seeds 1 -o s.xml 2>&1); rc=$?
  [ $rc -eq 2 ] && grep -q -- "-o: s.xml is the input given by --scenes" <<<"$out" || fail "regress record onto its scene: exit $rc: $out"
  cmp -s s.xml "$root/models/scenes/real_random.xml" || fail "the scene was changed"
}
# 5. A stale journal of an interrupted set whose file has since become a directory: cleared, not fatal.
mkdir -p t2/table2.md && echo partial > t2/table2.md.tmp
printf '%s\n' "$d/t2/table2.md" > t2/.swarmnav-commit-table2.md
out=$("$sn" table2 --rows 5x5/0 --trials 1 --methods orca --out t2 2>&1); rc=$?
grep -q "could not complete an interrupted write" <<<"$out" || fail "stale journal: no message: $out"
[ ! -e t2/.swarmnav-commit-table2.md ] || fail "the stale journal is still there"
[ $rc -eq 2 ] && grep -q "t2/table2.md: is a directory" <<<"$out" || fail "table2 onto a directory: exit $rc: $out"
rmdir t2/table2.md
"$sn" table2 --rows 5x5/0 --trials 1 --methods orca --out t2 >/dev/null 2>&1 || fail "table2 after the journal was cleared"
[ -s t2/table2.md ] && [ -s t2/table2.csv ] || fail "table2 wrote no set"
# 6. Filesystem errors on a read path: exit 2 naming it, no exception text.
ln -s loop1 loop2; ln -s loop2 loop1
out=$("$sn" eval --config loop1 --trials 1 2>&1); rc=$?
[ $rc -eq 2 ] && grep -q "loop1" <<<"$out" && ! grep -qi "terminate\|what()" <<<"$out" || fail "config symlink loop: exit $rc: $out"
out=$("$sn" eval "${quick[@]}" --json loop1 2>&1); rc=$?
[ $rc -eq 2 ] && grep -q "loop1: a loop of symbolic links" <<<"$out" || fail "output symlink loop: exit $rc: $out"
long=$(printf 'x%.0s' $(seq 1 300))
out=$("$sn" eval "${quick[@]}" --json "$long.json" 2>&1); rc=$?
[ $rc -eq 2 ] && grep -q "longer than 255 bytes" <<<"$out" || fail "over-long name: exit $rc: $out"
# 7. Two writers of one output set: the second is refused naming the first, which goes on. The first is
# long by construction (a million trials), and the second starts once the first's lock exists (an event).
"$sn" table2 --rows 20x20/10 --methods rvo --trials 1000000 --out busy >/dev/null 2>&1 &
first=$!
for _ in $(seq 1 600); do [ -e busy/.table2.md.swarmnav-lock ] && break; sleep 0.05; done
[ -e busy/.table2.md.swarmnav-lock ] || { kill $first; fail "the first writer took no lock"; }
out=$("$sn" table2 --rows 5x5/0 --methods orca --trials 1 --out busy 2>&1); rc=$?
kill $first; wait $first 2>/dev/null
[ $rc -eq 2 ] && grep -q "busy/table2.md: is being written by another swarmnav (pid $first)" <<<"$out" \
  || fail "second writer: exit $rc: $out"
echo "ok"
