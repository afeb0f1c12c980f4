#!/usr/bin/env python3
"""The run path users see, against an earlier commit, interleaved so that both see the same machine.

Builds vpipe and its plugins at COMMIT (in a scratch worktree) and at the checkout, then, ROUNDS
times, alternating which goes first:
  start-up   `vpipe --version` and `vpipe validate pipelines/fdcm_demo.yaml`, best of 5 wall times;
  one image  `vpipe run pipelines/threshold_stats.yaml` on one 16x16 PNG, best of 5;
  folder     `vpipe run pipelines/fdcm_demo.yaml` on 50 copies of fdcm_liu/ray_edges.pgm with
             --jobs 1 and --jobs 2: wall time, mean per-item field + match (timings_ms), peak RSS
             and minor page faults (getrusage of the child).
It then runs the checkout's `vp_fdcm_bench demo` at 1 and 2 threads, the in-process figures the
folder's per-item times are held against. Prints every round and the medians.

Usage, from the project root: bench/ab_run.py COMMIT [ROUNDS]   (default 5)
Data from VP_DATA_DIR (default ../shared/data).
"""
import json
import os
import re
import shutil
import statistics
import struct
import subprocess
import sys
import tempfile
import time
import zlib

ROOT = os.getcwd()
DATA = os.environ.get("VP_DATA_DIR", os.path.join(ROOT, "..", "shared", "data"))
RAY = os.path.join(DATA, "fdcm_liu", "ray_edges.pgm")
BOTTLE = os.path.join(DATA, "fdcm_liu", "handdrawn_bottle.txt")


def sh(*cmd, **kw):
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL, **kw)


def build(src, out, targets):
    sh("cmake", "-S", src, "-B", out, "-DCMAKE_BUILD_TYPE=Release")
    sh("cmake", "--build", out, "-j2", "--target", *targets)


def tiny_png(path):
    """A 16x16 grey PNG, written without any image library."""
    raw = b"".join(b"\x00" + bytes((x * 16 + y) % 256 for x in range(16)) for y in range(16))
    chunk = lambda kind, data: struct.pack(">I", len(data)) + kind + data + struct.pack(
        ">I", zlib.crc32(kind + data) & 0xFFFFFFFF)
    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", 16, 16, 8, 0, 0, 0, 0)) +
                chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b""))


def best_wall(cmd, n=5):
    times = []
    for _ in range(n):
        t = time.perf_counter()
        subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        times.append(time.perf_counter() - t)
    return 1000 * min(times)


def child_run(cmd):
    """Wall seconds, peak RSS (MB) and minor faults of one child, measured around it alone."""
    t = time.perf_counter()
    pid = os.fork()
    if pid == 0:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, 1)
        os.dup2(devnull, 2)
        os.execv(cmd[0], cmd)
    _, status, usage = os.wait4(pid, 0)
    wall = time.perf_counter() - t
    if status != 0:
        sys.exit("failed: " + " ".join(cmd))
    return wall, usage.ru_maxrss / 1024, usage.ru_minflt


def folder_run(vpipe, folder, out, jobs):
    shutil.rmtree(out, ignore_errors=True)
    wall, rss, faults = child_run([vpipe, "run", "pipelines/fdcm_demo.yaml", "-i", folder, "-o", out, "--set",
                                   "template=" + BOTTLE, "--jobs", str(jobs), "--quiet"])
    per_item = []
    with open(os.path.join(out, "results.jsonl")) as f:
        for line in f:
            t = json.loads(line)["timings_ms"]
            per_item.append(t["field"] + t["match"])
    return {"wall_s": wall, "field+match_ms": statistics.mean(per_item), "peak_MB": rss, "faults": faults}


def measure(vpipe, scratch):
    folder, tiny = os.path.join(scratch, "ray50"), os.path.join(scratch, "tiny")
    r = {
        "version_ms": best_wall([vpipe, "--version"]),
        "validate_ms": best_wall([vpipe, "validate", "pipelines/fdcm_demo.yaml", "--set", "template=" + BOTTLE,
                                  "-i", folder, "-o", os.path.join(scratch, "o")]),
        "tiny_run_ms": best_wall([vpipe, "run", "pipelines/threshold_stats.yaml", "-i", tiny, "-o",
                                  os.path.join(scratch, "tiny-out"), "--quiet"]),
    }
    for jobs in (1, 2):
        for k, v in folder_run(vpipe, folder, os.path.join(scratch, "o%d" % jobs), jobs).items():
            r["j%d_%s" % (jobs, k)] = v
    r["j2_speedup"] = r["j1_wall_s"] / r["j2_wall_s"]
    return r


def bench_demo(binary, threads):
    out = subprocess.run([binary, "demo"], check=True, capture_output=True, text=True,
                         env=dict(os.environ, VP_BENCH_THREADS=str(threads))).stdout
    m = re.search(r"whole ([0-9.]+) ms \(fit ([0-9.]+)", out)
    return float(m.group(1)), float(m.group(2))


def main():
    commit = sys.argv[1]
    rounds = int(sys.argv[2]) if len(sys.argv) > 2 else 5
    base, new = "build-ab/run-base", "build-ab/run-new"
    shutil.rmtree("build-ab/src", ignore_errors=True)
    sh("git", "worktree", "add", "-f", "--detach", "build-ab/src", commit, stderr=subprocess.DEVNULL)
    plugins = ["vpipe_cli", "io", "image", "edges", "lines", "fdcm"]
    build("build-ab/src", base, plugins)
    sh("git", "worktree", "remove", "--force", "build-ab/src")
    build(".", new, plugins)
    sh("cmake", "-S", ".", "-B", new, "-DVP_BUILD_BENCH=ON")
    sh("cmake", "--build", new, "-j2", "--target", "vp_fdcm_bench")

    scratch = tempfile.mkdtemp(prefix="vpipe_ab_run_")
    os.makedirs(os.path.join(scratch, "ray50"))
    for i in range(50):
        shutil.copy(RAY, os.path.join(scratch, "ray50", "ray_%02d.pgm" % i))
    os.makedirs(os.path.join(scratch, "tiny"))
    tiny_png(os.path.join(scratch, "tiny", "tiny.png"))

    results = {"base": [], "checkout": []}
    for r in range(rounds):
        for who in (("base", "checkout") if r % 2 == 0 else ("checkout", "base")):
            tree = base if who == "base" else new
            results[who].append(measure(os.path.join(ROOT, tree, "bin", "vpipe"), scratch))
            print(who, json.dumps({k: round(v, 2) for k, v in results[who][-1].items()}), flush=True)
    demo = {t: [bench_demo(os.path.join(new, "bin", "vp_fdcm_bench"), t) for _ in range(3)] for t in (1, 2)}
    shutil.rmtree(scratch)

    print("\nmedians over %d rounds (base = %s):" % (rounds, commit))
    for key in results["base"][0]:
        b = statistics.median(x[key] for x in results["base"])
        c = statistics.median(x[key] for x in results["checkout"])
        print("  %-22s base %10.2f  checkout %10.2f  (checkout/base %.2f)" % (key, b, c, c / b if b else 0))
    for t in (1, 2):
        whole = statistics.median(w for w, _ in demo[t])
        fit = statistics.median(f for _, f in demo[t])
        print("  vp_fdcm_bench demo, %d thread(s): whole %.2f ms, of which fit %.2f: field + match %.2f ms" %
              (t, whole, fit, whole - fit))
    w1 = statistics.median(w for w, _ in demo[1])
    w2 = statistics.median(w for w, _ in demo[2])
    print("  one item at two cores (in process): %.2f of its one-core time" % (w2 / w1))


if __name__ == "__main__":
    main()
