#!/usr/bin/env bash
# one_custom_reader.sh ROOT: src/sim/custom_section.cc (ReadCustomKeys) is the only code that reads a
# model's <custom> section; everything else reads the keys through KeyReader and the key table.
set -uo pipefail
root=$1
hits=$(grep -rnE "numeric_data|text_data|mjOBJ_NUMERIC|mjOBJ_TEXT|name_numericadr|name_textadr" \
         --include=*.cc --include=*.h "$root/src" "$root/plugin" | grep -v "^$root/src/sim/custom_section\.\(cc\|h\):")
if [ -n "$hits" ]; then
  echo "FAILED: <custom> read outside src/sim/custom_section.cc:"; echo "$hits"; exit 1
fi
echo "ok: one reader of <custom>"
