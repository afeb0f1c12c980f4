#!/bin/bash
# Reproduces the figures in docs/PERFORMANCE.md: builds a Release tree with the benchmarks in
# build-bench/, runs the engine and vision-kernel benchmarks, then times the shipped pipelines
# through the vpipe CLI on generated images. Run from the project root.
set -euo pipefail
cmake -S . -B build-bench -DCMAKE_BUILD_TYPE=Release -DVP_BUILD_TESTS=ON -DVP_BUILD_BENCH=ON >/dev/null
cmake --build build-bench -j2 --target vp_engine_bench vp_contour_bench vp_lines_bench vp_fdcm_bench vpipe_cli io image edges contour lines fdcm vp_make_shapes >/dev/null
echo "machine: $(nproc) cores, $(lscpu | sed -n 's/^Model name: *//p')"
echo
build-bench/bin/vp_engine_bench
echo
build-bench/bin/vp_contour_bench
echo
build-bench/bin/vp_lines_bench
echo
build-bench/bin/vp_fdcm_bench

images=build-bench/bench-images
[ -d "$images" ] || build-bench/bin/vp_make_shapes "$images" --count 400 --size 640x480 >/dev/null
echo "cli: pipelines/threshold_stats.yaml on 400 generated 640x480 PNGs (wall time, best of 3)"
for jobs in 1 2; do
  best=999
  for _ in 1 2 3; do
    rm -rf build-bench/bench-out
    t0=$(date +%s.%N)
    build-bench/bin/vpipe run pipelines/threshold_stats.yaml --input "$images" --output build-bench/bench-out --jobs $jobs --quiet
    best=$(awk -v a="$(date +%s.%N)" -v b="$t0" -v m="$best" 'BEGIN { t = a - b; print (t < m ? t : m) }')
  done
  awk -v t="$best" -v j=$jobs 'BEGIN { printf "  --jobs %d: %.3f s (%.0f items/s)\n", j, t, 400 / t }'
  # Mean per-item time of each stage in the last run, from the records' timings_ms.
  for stage in source gray blur mask; do
    grep -o "\"$stage\":[0-9.]\+" build-bench/bench-out/results.jsonl | awk -F: -v st=$stage '{ s += $2 } END { printf "    %-6s %.3f ms/item\n", st, s / NR }'
  done
  eval "cli_$jobs=$best"
done
awk -v a="$cli_1" -v b="$cli_2" 'BEGIN { printf "  => speed-up %.2fx\n", a / b }'

echo "cli: pipelines/edges_contours.yaml on the same 400 images, --jobs 2 (wall time, best of 3)"
best=999
for _ in 1 2 3; do
  rm -rf build-bench/bench-out
  t0=$(date +%s.%N)
  build-bench/bin/vpipe run pipelines/edges_contours.yaml --input "$images" --output build-bench/bench-out --jobs 2 --quiet
  best=$(awk -v a="$(date +%s.%N)" -v b="$t0" -v m="$best" 'BEGIN { t = a - b; print (t < m ? t : m) }')
done
awk -v t="$best" 'BEGIN { printf "  %.3f s (%.0f items/s)\n", t, 400 / t }'
for stage in source edges contour contour_image overlay; do
  grep -o "\"$stage\":[0-9.]\+" build-bench/bench-out/results.jsonl | awk -F: -v st=$stage '{ s += $2 } END { printf "    %-13s %.3f ms/item\n", st, s / NR }'
done

# The FDCM demo on ray's edge map through the CLI: process start, plugin loading, field memory
# touched for the first time, 8 query scales x 3 aspects (what the acceptance check times).
data=${VP_DATA_DIR:-../shared/data}
if [ -f "$data/fdcm_liu/ray_edges.pgm" ]; then
  echo "cli: pipelines/fdcm_demo.yaml on ray_edges.pgm (wall time, best of 5)"
  mkdir -p build-bench/bench-fdcm-in && cp "$data/fdcm_liu/ray_edges.pgm" build-bench/bench-fdcm-in/
  best=999
  for _ in 1 2 3 4 5; do
    rm -rf build-bench/bench-out
    t0=$(date +%s.%N)
    build-bench/bin/vpipe run pipelines/fdcm_demo.yaml --input build-bench/bench-fdcm-in --set template="$data/fdcm_liu/handdrawn_bottle.txt" \
      --output build-bench/bench-out --quiet
    best=$(awk -v a="$(date +%s.%N)" -v b="$t0" -v m="$best" 'BEGIN { t = a - b; print (t < m ? t : m) }')
  done
  awk -v t="$best" 'BEGIN { printf "  %.3f s (reference 2.35 s: %.0fx)\n", t, 2.35 / t }'
  for stage in source edges lines field match overlay; do
    grep -o "\"$stage\":[0-9.]\+" build-bench/bench-out/results.jsonl | awk -F: -v st=$stage '{ s += $2 } END { printf "    %-8s %.3f ms\n", st, s / NR }'
  done
fi

# Peak memory of a real folder run, 10,000 vs 100,000 small images (needs GNU time; ~2 minutes).
if [ "${VP_BENCH_BIG:-0}" = 1 ]; then
  echo
  echo "cli memory: threshold_stats on folders of 32x32 PNGs, --jobs 2, peak RSS (GNU time)"
  for n in 10000 100000; do
    dir=build-bench/bench-folder-$n
    [ -d "$dir" ] || build-bench/bin/vp_make_shapes "$dir" --count $n --size 32x32 >/dev/null
    rm -rf build-bench/bench-big-out
    /usr/bin/time -f "%M %e" -o build-bench/time.txt \
      build-bench/bin/vpipe run pipelines/threshold_stats.yaml --input "$dir" --output build-bench/bench-big-out --jobs 2 --quiet
    read -r kb secs <build-bench/time.txt
    awk -v n=$n -v kb="$kb" -v s="$secs" 'BEGIN { printf "  %6d images: peak RSS %.1f MiB, %.1f s (%.0f items/s)\n", n, kb / 1024, s, n / s }'
  done
fi

# Part detection: one query set of 4 views against 8 drawings, both modes, on the example kit
# (rendered by the README's demo, so it needs xvfb-run).
if command -v xvfb-run >/dev/null; then
  echo
  echo "detect: vp_detect_bench on the example kit (examples/detect_parts_demo.sh build-bench)"
  [ -d build-bench/kit/queries ] || examples/detect_parts_demo.sh build-bench >/dev/null
  for set in plank_2_holes_0 l_bracket_0 frame_0; do
    build-bench/bin/vp_detect_bench build-bench/kit/drawings "build-bench/kit/queries/$set" | sed "s/^/  $set: /"
  done
  echo "render: render.Views drawing of a kit part at 400x400 (ms per item after the first)"
  grep -o '"drawing":[0-9.]\+' build-bench/kit/drawings/drawings.jsonl | cut -d: -f2 | sort -n | head -8 | tr '\n' ' '
  echo
  # Viewpoint pose: a view sphere of LM-O's can (real data) and one of its photos.
  if [ -d "${VP_DATA_DIR:-../shared/data}/lmo" ]; then
    cmake --build build-bench -j2 --target vp_pose_bench >/dev/null
    echo "pose: vp_pose_bench (LM-O's can, 90 views x 36 rolls)"
    xvfb-run -a build-bench/bin/vp_pose_bench | sed 's/^/  /'
  fi
fi
# Multi-view: back-projection, the visual hull (the dino when the data is there), assembly states.
cmake --build build-bench -j2 --target vp_voxel_bench vp_assembly_bench >/dev/null
echo "voxel: vp_voxel_bench"
build-bench/bin/vp_voxel_bench | sed 's/^/  /'
echo "assembly: vp_assembly_bench"
build-bench/bin/vp_assembly_bench | sed 's/^/  /'
cmake --build build-bench -j2 --target vp_deadline_bench >/dev/null
echo "time limits: vp_deadline_bench (ms from the deadline to the kernel's stop, worst of five)"
build-bench/bin/vp_deadline_bench | sed 's/^/  /'
cmake --build build-bench -j2 --target vp_image_decode_bench vp_codecs vp_imgcodecs >/dev/null
echo "image files: vp_image_decode_bench (our JPEG, PNG and PNM decoders and PNG encoder against OpenCV's, median of 31)"
build-bench/bin/vp_image_decode_bench ../shared/data/fdcm_liu/ray_edges.pgm ../shared/data/fdcm_liu/*.jpg ../shared/data/opencv/box.png \
  ../shared/data/middlebury/dinoSparseRing/dinoSR0003.png | sed 's/^/  /'
