#!/usr/bin/env bash
# Mutation check: applies each mutation of Testing/mutations.txt (one per line: a file, the
# exact text, its replacement, separated by " ||| "; \n stands for a line break, and the
# first occurrence is replaced) to a copy of the tree, rebuilds it
# incrementally, runs the suite, and reports which mutations the suite catches (a test fails),
# which survive (every test passes: a hole in the suite) and which are stale (their text is no
# longer in the file). Takes minutes per mutation; not part of .ci/run.
#
#   bash scripts/mutate.sh [PATTERN]    # only mutations whose line contains PATTERN
#
# Exit status: 0 when every mutation is caught, 1 otherwise.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
work=${FRACTURE_MUTATION_DIR:-/tmp/fracture-mutants}
pattern=${1:-}
bash "$root/scripts/setup-debian.sh" >/dev/null
mkdir -p "$work"
# A copy of the tracked files, and a build of it (incremental after the first run).
rm -rf "$work/tree"
mkdir -p "$work/tree"
(cd "$root" && git ls-files -z | xargs -0 cp --parents -t "$work/tree")
cmake -S "$work/tree" -B "$work/build" -G Ninja -DCMAKE_BUILD_TYPE=Release >"$work/configure.log" 2>&1 ||
  { cat "$work/configure.log"; exit 1; }
caught=0 survived=0 stale=0
while IFS= read -r line; do
  [[ -z "$line" || "$line" == \#* ]] && continue
  [[ -n "$pattern" && "$line" != *"$pattern"* ]] && continue
  file=${line%% ||| *}
  rest=${line#* ||| }
  text=${rest%% ||| *}
  replacement=${rest#* ||| }
  cp "$root/$file" "$work/tree/$file"
  if ! /usr/bin/python3 - "$work/tree/$file" "$text" "$replacement" <<'EOF'
import sys
path, text, replacement = (a.replace("\\n", "\n") for a in sys.argv[1:])
source = open(path).read()
if text not in source:
    sys.exit(1)
open(path, "w").write(source.replace(text, replacement, 1))
EOF
  then
    echo "STALE     $file: $text"
    stale=$((stale + 1))
    continue
  fi
  if ! cmake --build "$work/build" >"$work/build.log" 2>&1 </dev/null; then
    echo "CAUGHT    $file: $text -> $replacement (does not build)"
    caught=$((caught + 1))
  # </dev/null: the suite's mpiexec reads standard input, which is the mutation list here.
  # FractureMutationsApply is left out: a mutant's own line no longer applies, by design.
  elif (cd "$work/build" && xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" ctest -j 2 \
    -E '^FractureMutationsApply$' >"$work/test.log" 2>&1 </dev/null); then
    echo "SURVIVED  $file: $text -> $replacement"
    survived=$((survived + 1))
  else
    failing=$(grep -E '^\s+[0-9]+ - ' "$work/test.log" | sed 's/^ *[0-9]* - //' | tr '\n' ' ')
    echo "CAUGHT    $file: $text -> $replacement (by $failing)"
    caught=$((caught + 1))
  fi
  cp "$root/$file" "$work/tree/$file"
done <"$root/Testing/mutations.txt"
cmake --build "$work/build" >/dev/null 2>&1 || true
echo "$caught caught, $survived survived, $stale stale"
[ "$survived" -eq 0 ] && [ "$stale" -eq 0 ]
