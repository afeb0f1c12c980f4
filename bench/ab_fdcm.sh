#!/bin/bash
# A/B of the matcher's kernels against an earlier commit, interleaved so that both see the same
# machine: builds vp_fdcm_bench at COMMIT (in a scratch worktree) and at the checkout, then runs
# `vp_fdcm_bench field template` of each in turn RUNS times and prints each run's figures and the
# medians. Usage, from the project root: bench/ab_fdcm.sh COMMIT [RUNS]   (default 7)
set -euo pipefail
commit=$1 runs=${2:-7}
base=build-ab/base new=build-ab/new
rm -rf build-ab/src && git worktree add -f --detach build-ab/src "$commit" >/dev/null 2>&1
cmake -S build-ab/src -B "$base" -DCMAKE_BUILD_TYPE=Release -DVP_BUILD_BENCH=ON >/dev/null
cmake -S . -B "$new" -DCMAKE_BUILD_TYPE=Release -DVP_BUILD_BENCH=ON >/dev/null
cmake --build "$base" -j2 --target vp_fdcm_bench >/dev/null
cmake --build "$new" -j2 --target vp_fdcm_bench >/dev/null
git worktree remove --force build-ab/src
figures() {  # "field=ms" and "<kernel>=ms per extra template" for each kernel the bench reports
  "$1" field template 2>&1 | sed -n -e 's/.*ours \([0-9.]*\) ms.*/field=\1/p' \
    -e 's/^extra templates, \(.*\) kernel: \([0-9.]*\) ms.*/\1=\2/p' \
    -e 's/^extra templates (24 scale\/aspect variants each, \(.*\) kernel).*-> \([0-9.]*\) ms.*/\1=\2/p' |
    tr ' ' _ | paste -sd' '
}
: >build-ab/runs.txt
for r in $(seq 1 "$runs"); do
  echo "base $(figures $base/bin/vp_fdcm_bench)" | tee -a build-ab/runs.txt
  echo "checkout $(figures $new/bin/vp_fdcm_bench)" | tee -a build-ab/runs.txt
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
PY
