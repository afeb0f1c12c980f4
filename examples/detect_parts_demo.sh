#!/bin/bash
# The README's first command after the build: generates the example kit (10 parts as meshes, 4
# objects in no kit), renders each part's manual-style drawing and 5 photo query sets of 4 views
# per part and per distractor, runs detect_parts (candidates, paper 000's Table II) and
# detect_parts_direct (Table I) on them and prints both tables. Usage: detect_parts_demo.sh [BUILD]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
bin=$build/bin
kit=$build/kit
command -v xvfb-run >/dev/null || { echo "detect_parts_demo: needs xvfb-run (apt-get install xvfb) to render" >&2; exit 1; }

"$bin/vp_make_kit" "$kit"
xvfb-run -a "$bin/vpipe" run pipelines/render_drawings.yaml --input "$kit/parts" --output "$kit/drawings" -q
xvfb-run -a "$bin/vpipe" run pipelines/render_query_sets.yaml --input "$kit/parts" --output "$kit/queries" \
  --set copies=5 -q
xvfb-run -a "$bin/vpipe" run pipelines/render_query_sets.yaml --input "$kit/distractors" --output "$kit/queries" \
  --set copies=5 --set seed=99 -q
for pipeline in detect_parts detect_parts_direct; do
  "$bin/vpipe" run "pipelines/$pipeline.yaml" --input "$kit/queries" --set templates="$kit/drawings" \
    --output "$kit/$pipeline" -q
done
"$bin/vp_detection_table" "$kit/detect_parts/results.jsonl" "$kit/detect_parts_direct/results.jsonl"
echo "drawings: $kit/drawings  query sets: $kit/queries  overlays: $kit/detect_parts/overlays"
