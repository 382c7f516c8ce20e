#!/usr/bin/env bash
# expect_exit.sh CODE PATTERN BINARY ARGS...: runs BINARY ARGS (at most 10 s), checks the exit code and
# that the output contains PATTERN (fixed string; empty matches anything). A refused command (CODE != 0)
# must leave no output behind: a path its --out / -o / --plot / --frames / --video / --junit options
# name is afterwards as it was before (absent, or unchanged), and the working directory gains no entry.
code=$1; pattern=$2; shift 2
outputs=()
prev=
for a in "$@"; do
  case $prev in --out|-o|--plot|--frames|--video|--junit) outputs+=("$a") ;; esac
  prev=$a
done
snapshot() { for p in "${outputs[@]}"; do [ -e "$p" ] && find "$p" -printf '%p %s %T@\n' || echo "$p absent"; done; ls -A; }
before=$(snapshot)
out=$(timeout 10 "$@" 2>&1 </dev/null); rc=$?
if [ "$rc" -eq 124 ]; then echo "did not finish within 10 s: $*"; exit 1; fi
if [ "$rc" -ne "$code" ]; then echo "expected exit $code, got $rc: $out"; exit 1; fi
if [ -n "$pattern" ] && ! grep -qF -- "$pattern" <<<"$out"; then echo "missing '$pattern' in: $out"; exit 1; fi
if [ "$code" -ne 0 ]; then
  after=$(snapshot)
  if [ "$before" != "$after" ]; then
    echo "a refused command left output behind: $(diff <(echo "$before") <(echo "$after") | grep '^>')"; exit 1
  fi
fi
exit 0
