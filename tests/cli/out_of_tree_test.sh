#!/bin/bash
# Installs the build into a scratch prefix, then builds examples/custom_matcher and a fresh
# `vpipe new-plugin` scaffold out of tree against the installed package, and runs both through the
# installed vpipe. Usage: out_of_tree_test.sh BUILD_DIR SOURCE_DIR WORK_DIR
set -euo pipefail
build=$1 src=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
fail() { echo "FAIL: $*" >&2; exit 1; }
step() { echo "-- $*"; }

step "install into $work/prefix"
cmake --install "$build" --prefix "$work/prefix" >"$work/install.log" || fail "install failed: $(tail -3 "$work/install.log")"
vpipe=$work/prefix/bin/vpipe
[ -x "$vpipe" ] || fail "no installed vpipe"
# Outputs are captured before grep reads them: `prog | grep -q` under pipefail fails whenever grep
# quits at its match while the program is still writing (SIGPIPE).
own=$("$vpipe" plugins) || fail "the installed vpipe cannot list its plugins"
grep -q "^image 0.1.0" <<<"$own" || fail "the installed vpipe does not find its own plugins"
bash "$src/tests/cli/runpath_test.sh" "$work/prefix" >/dev/null || fail "$(bash "$src/tests/cli/runpath_test.sh" "$work/prefix")"

"$work/prefix/bin/vp_make_shapes" "$work/shapes" --count 4 >/dev/null

step "examples/custom_matcher against the installed SDK"
cmake -S "$src/examples/custom_matcher" -B "$work/cm" -DCMAKE_PREFIX_PATH="$work/prefix" -DCMAKE_BUILD_TYPE=Release >"$work/cm.log" 2>&1 \
  || fail "configure failed: $(grep -m3 -i error "$work/cm.log")"
cmake --build "$work/cm" -j2 >>"$work/cm.log" 2>&1 || fail "build failed: $(grep -m3 -i error "$work/cm.log")"
export VP_PLUGIN_PATH=$work/cm
listing=$("$vpipe" plugins)
grep -q "^custom_matcher 0.1.0" <<<"$listing" || fail "custom_matcher not listed: $listing"
grep -q REJECTED <<<"$listing" && fail "a plugin was rejected: $listing"
template=$(ls "$work"/shapes/*.png | head -1)
"$vpipe" run "$src/examples/custom_matcher/pipeline.yaml" --input "$work/shapes" --output "$work/cm-out" --set template="$template" --quiet \
  || fail "the custom matcher pipeline failed"
[ "$(grep -c '"status":"ok"' "$work/cm-out/results.jsonl")" = 4 ] || fail "expected 4 ok records: $(cat "$work/cm-out/results.jsonl")"
# The template is the first image itself, so its own match scores 1 at the origin.
grep -m1 "$(basename "${template%.png}")" "$work/cm-out/results.jsonl" | grep -qE '"match":\{"score":(1|0\.99[0-9]*),"x":0,"y":0' \
  || fail "the template does not match itself: $(head -1 "$work/cm-out/results.jsonl")"

step "vpipe new-plugin scaffold, built with the command it prints (installed vpipe, then build tree)"
for tree in installed build; do
  if [ $tree = installed ]; then exe=$vpipe; else exe=$build/bin/vpipe; fi
  printed=$("$exe" new-plugin demo_$tree --dir "$work" | sed -n 2p)
  grep -q "CMAKE_PREFIX_PATH=/" <<<"$printed" || fail "new-plugin printed no CMAKE_PREFIX_PATH: $printed"
  (eval "$printed") >"$work/demo_$tree.log" 2>&1 || fail "the printed build command failed: $printed: $(grep -m3 -i error "$work/demo_$tree.log")"
  export VP_PLUGIN_PATH=$work/demo_$tree/build
  described=$("$exe" describe demo_$tree.Invert) || fail "describe demo_$tree.Invert failed"
  grep -q "max_value" <<<"$described" || fail "describe demo_$tree.Invert shows no parameter"
  "$exe" run "$work/demo_$tree/pipeline.yaml" --input "$work/shapes" --output "$work/demo_$tree-out" --quiet \
    || fail "the scaffold's pipeline failed"
  [ "$(ls "$work/demo_$tree-out/inverted" | wc -l)" = 4 ] || fail "expected 4 inverted images"
done
echo "out-of-tree plugins OK"
