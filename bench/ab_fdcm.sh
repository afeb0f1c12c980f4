#!/bin/bash
# A/B of the matcher's kernels against an earlier commit, interleaved so that both see the same
# machine: builds vp_fdcm_bench at COMMIT (in a scratch worktree) and at the checkout, then runs
# `vp_fdcm_bench field template` of each RUNS times, in ABBA order (COMMIT first in odd runs, the
# checkout first in even ones, so that neither always follows the other), and prints each run's
# figures, the medians and the median of the runs' checkout/COMMIT ratios.
# Usage, from the project root: bench/ab_fdcm.sh COMMIT [RUNS]   (default 8). With AB_NO_THP=1 each
# bench runs with transparent huge pages disabled for it (prctl PR_SET_THP_DISABLE): whether the
# fields get huge pages depends on the machine's moment, and moves the search by 10-30 %.
set -euo pipefail
commit=$1 runs=${2:-8}
base=build-ab/base new=build-ab/new
rm -rf build-ab/src && git worktree add -f --detach build-ab/src "$commit" >/dev/null 2>&1
cmake -S build-ab/src -B "$base" -DCMAKE_BUILD_TYPE=Release -DVP_BUILD_BENCH=ON >/dev/null
cmake -S . -B "$new" -DCMAKE_BUILD_TYPE=Release -DVP_BUILD_BENCH=ON >/dev/null
cmake --build "$base" -j2 --target vp_fdcm_bench >/dev/null
cmake --build "$new" -j2 --target vp_fdcm_bench >/dev/null
git worktree remove --force build-ab/src
run_bench() {
  if [ "${AB_NO_THP:-0}" = 1 ]; then
    python3 -c 'import ctypes, os, sys
if ctypes.CDLL(None).prctl(41, 1, 0, 0, 0) != 0: sys.exit("prctl(PR_SET_THP_DISABLE) failed")
os.execv(sys.argv[1], sys.argv[1:])' "$@"
  else
    "$@"
  fi
}
figures() {  # "field=ms" and "<kernel>=ms per extra template" for each kernel the bench reports
  run_bench "$PWD/$1" field template 2>&1 | sed -n -e 's/.*ours \([0-9.]*\) ms.*/field=\1/p' \
    -e 's/^extra templates, \(.*\) kernel: \([0-9.]*\) ms.*/\1=\2/p' \
    -e 's/^extra templates (24 scale\/aspect variants each, \(.*\) kernel).*-> \([0-9.]*\) ms.*/\1=\2/p' |
    tr ' ' _ | paste -sd' '
}
: >build-ab/runs.txt
for r in $(seq 1 "$runs"); do
  if [ $((r % 2)) = 1 ]; then order="base checkout"; else order="checkout base"; fi
  for who in $order; do
    if [ $who = base ]; then bin=$base; else bin=$new; fi
    echo "$who $(figures $bin/bin/vp_fdcm_bench)" | tee -a build-ab/runs.txt
  done
done
echo "medians in ms (range; field = the 600x450 field, the others = per extra template with that kernel):"
python3 - build-ab/runs.txt <<'PY'
import sys, statistics, collections
runs = collections.defaultdict(list)
for line in open(sys.argv[1]):
    who, *pairs = line.split()
    for p in pairs:
        name, value = p.split("=")
        runs[(name, who)].append(float(value))
for (name, who), v in sorted(runs.items()):
    print(f"  {name:18s} {who:9s} {statistics.median(v):7.3f}  ({min(v):.3f}-{max(v):.3f}, {len(v)} runs)")
for name in sorted({n for n, w in runs if w == "base"}):
    b, c = runs[(name, "base")], runs.get((name, "checkout"), [])
    if len(b) == len(c):
        ratios = [y / x for x, y in zip(b, c)]
        print(f"  {name:18s} checkout/base per run: median {statistics.median(ratios):.2f} ({min(ratios):.2f}-{max(ratios):.2f})")
PY
