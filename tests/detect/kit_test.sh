#!/bin/bash
# The detection pipelines on the generated kit (3 photo sets of 4 views per part and per
# distractor): detect_parts decides at least 95 % of the part sets right (the issue's target) and
# answers "unknown" for at least 90 % of the distractor sets, detect_parts_direct at least 90 % —
# measured: 30 of 30 and 12 of 12 in both modes; the floors leave one set's slack, as llvmpipe may
# raster a pixel differently on another CPU; then bad input — a template folder with no usable drawing, a query set
# with a corrupt view, a mesh that does not parse — gives clear errors naming the file, and the
# runs go on. Usage: kit_test.sh BIN_DIR SOURCE_DIR WORK_DIR
set -euo pipefail
bin=$1 src=$2 work=$3
if [ -z "${DISPLAY:-}" ]; then
  [ -n "${CI:-}" ] && { echo "FAIL: CI needs an X server (xvfb-run) to render the kit"; exit 1; }
  echo "SKIP: no X display to render the kit with (install xvfb: ctest then runs this under xvfb-run)"; exit 77
fi
# Under the sanitizers, leaks are not checked in runs that render: Mesa's GL driver leaves
# allocations at exit.
render() { ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0" "$@"; }
fail() { echo "FAIL: $*"; exit 1; }
rm -rf "$work" && mkdir -p "$work"
cd "$src"

"$bin/vp_make_kit" "$work/kit" >/dev/null
render "$bin/vpipe" run pipelines/render_drawings.yaml -i "$work/kit/parts" -o "$work/drawings" -q
render "$bin/vpipe" run pipelines/render_query_sets.yaml -i "$work/kit/parts" -o "$work/queries" --set copies=3 -q
render "$bin/vpipe" run pipelines/render_query_sets.yaml -i "$work/kit/distractors" -o "$work/queries" \
  --set copies=3 --set seed=99 -q
for p in detect_parts detect_parts_direct; do
  "$bin/vpipe" run pipelines/$p.yaml -i "$work/queries" --set templates="$work/drawings" -o "$work/$p" -q \
    || fail "$p failed"
done
"$bin/vp_detection_table" --require-accuracy 0.95 --require-rejection 0.9 "$work/detect_parts/results.jsonl" \
  "$work/detect_parts_direct/results.jsonl" || fail "detect_parts is under its floor"
"$bin/vp_detection_table" --require-accuracy 0.9 "$work/detect_parts_direct/results.jsonl" >/dev/null \
  || fail "detect_parts_direct is under its floor"
grep -q '"cost1":null' "$work/detect_parts_direct/results.jsonl" || fail "direct mode reports a cost1"
[ "$(ls "$work/detect_parts/overlays" | wc -l)" -ge 40 ] || fail "an overlay per query set is missing"

# A template folder with no usable drawing: one error naming the folder and each file.
mkdir -p "$work/bad_drawings" && echo "not an image" > "$work/bad_drawings/leg.png"
head -c 300 "$work/drawings/frame.png" > "$work/bad_drawings/frame.png"
if "$bin/vpipe" run pipelines/detect_parts.yaml -i "$work/queries" --set templates="$work/bad_drawings" \
  -o "$work/bad1" -q 2>"$work/bad1.log"; then fail "a folder with no usable drawing was accepted"; fi
grep -q "no usable drawing in" "$work/bad1.log" && grep -q "frame.png" "$work/bad1.log" \
  || fail "unclear error: $(cat "$work/bad1.log")"

# A query set with a corrupt view: that set's record names the file, the others are decided.
mkdir -p "$work/some" && cp -r "$work/queries/leg_0" "$work/queries/frame_0" "$work/some/"
head -c 200 "$work/queries/leg_0/view1.png" > "$work/some/leg_0/view1.png"
status=0
"$bin/vpipe" run pipelines/detect_parts.yaml -i "$work/some" --set templates="$work/drawings" -o "$work/bad2" -q \
  2>/dev/null || status=$?
[ "$status" = 1 ] || fail "a corrupt view should exit 1, got $status"
grep '"item":"leg_0"' "$work/bad2/results.jsonl" | grep -q 'leg_0/view1.png' || fail "the corrupt view is not named"
grep '"item":"frame_0"' "$work/bad2/results.jsonl" | grep -q '"part":"frame"' || fail "the good set was not decided"

# A mesh that does not parse: its item fails naming it, the others render.
mkdir -p "$work/meshes" && cp "$work/kit/parts/leg.obj" "$work/meshes/" && echo "v 1 2" > "$work/meshes/broken.obj"
status=0
render "$bin/vpipe" run pipelines/render_drawings.yaml -i "$work/meshes" -o "$work/bad3" -q 2>"$work/bad3.log" || status=$?
[ "$status" = 1 ] || fail "a broken mesh should exit 1, got $status: $(cat "$work/bad3.log")"
grep '"item":"broken"' "$work/bad3/drawings.jsonl" | grep -q "broken.obj" || fail "the broken mesh is not named"
[ -f "$work/bad3/leg.png" ] || fail "the good mesh was not drawn"
echo "PASS"
