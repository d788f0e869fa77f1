#!/usr/bin/env python3
"""The Python module's cost, measured (a benchmark, not a test): writes bench/results/python-<host>.md.

1. At 1e6 random pixels (height 0), SensorModel.image_to_ground and ground_to_image from Python
   against the engine's C++ batch face on the same ISD, as `swath bench` times it (its batch,
   one-thread column: the serial kernel, no Python, no precision output, buffers reused).
2. Two Python threads calling image_to_ground (threads=1 each) at once, against one: the GIL is
   released while a batch runs, so two cores should give close to 2x.
3. What a knoten-style user does today, one point per call: a Python loop calling
   image_to_ground with one pixel, and a loop over swath.utilities doing only the first two steps
   of a frame camera's ray (computeDistortedFocalPlaneCoordinates, createCameraLookVector);
   the batch call's throughput against each.

    PYTHONPATH=build/python /usr/bin/python3 bench/python_bench.py build/engine/swath ../shared/isds
"""

import json
import os
import pathlib
import platform
import subprocess
import sys
import tempfile
import threading
import time

import numpy as np

import swath

POINTS = 1_000_000
REPETITIONS = 5


def best_seconds(call, repetitions=REPETITIONS):
    """The fastest of the repetitions: on a shared machine the least disturbed run."""
    times = []
    for _ in range(repetitions):
        start = time.perf_counter()
        call()
        times.append(time.perf_counter() - start)
    return min(times)


def cpp_batch_mpts(program, isd_dir, name):
    """`swath bench`'s batch figure on one thread for workload `name` (the median of its
    repetitions), the best of three runs, Mpts/s."""
    return max(cpp_batch_mpts_once(program, isd_dir, name) for _ in range(3))


def cpp_batch_mpts_once(program, isd_dir, name):
    with tempfile.TemporaryDirectory() as tmp:
        out = pathlib.Path(tmp) / "bench.json"
        subprocess.run([program, "bench", "--points", str(POINTS), "--repetitions", str(REPETITIONS),
                        "--threads", "1", "--isd-dir", isd_dir, "--filter", name, "--json", str(out)],
                       check=True, capture_output=True)
        figures = json.loads(out.read_text())
    for row in figures["kernels"]:
        if row["kernel"] == name:
            return row["batch_per_s"] * 1e-6
    raise SystemExit(f"swath bench did not measure {name}: {figures}")


def main():
    program, isd_dir = sys.argv[1], sys.argv[2]
    load_before = os.getloadavg()
    rng = np.random.default_rng(20261215)
    lines = []
    for stem in ["ctx_isd", "messmdis_isd"]:
        m = swath.SensorModel(pathlib.Path(isd_dir) / f"{stem}.json")
        nl, ns = m.image_size
        line = rng.uniform(0.0, nl, POINTS)
        sample = rng.uniform(0.0, ns, POINTS)
        xyz, _ = m.image_to_ground(line, sample, 0.0, threads=0)
        t_i2g = best_seconds(lambda: m.image_to_ground(line, sample, 0.0, threads=1))
        t_g2i = best_seconds(lambda: m.ground_to_image(xyz, threads=1))
        cpp_i2g = cpp_batch_mpts(program, isd_dir, f"image_to_ground/{stem}")
        cpp_g2i = cpp_batch_mpts(program, isd_dir, f"ground_to_image/{stem}")
        py_i2g, py_g2i = POINTS / t_i2g * 1e-6, POINTS / t_g2i * 1e-6
        lines.append(f"| image_to_ground/{stem} | {cpp_i2g:.2f} | {py_i2g:.2f} | {py_i2g / cpp_i2g:.3f} |")
        lines.append(f"| ground_to_image/{stem} | {cpp_g2i:.2f} | {py_g2i:.2f} | {py_g2i / cpp_g2i:.3f} |")

    # Two Python threads at once, each its own 1e6 points, one engine thread each.
    m = swath.SensorModel(pathlib.Path(isd_dir) / "ctx_isd.json")
    nl, ns = m.image_size
    batches = [(rng.uniform(0.0, nl, POINTS), rng.uniform(0.0, ns, POINTS)) for _ in range(2)]
    one = best_seconds(lambda: m.image_to_ground(*batches[0], 0.0, threads=1))

    def two_threads():
        workers = [threading.Thread(target=m.image_to_ground, args=(*b, 0.0, 1)) for b in batches]
        for w in workers:
            w.start()
        for w in workers:
            w.join()

    two = best_seconds(two_threads)
    speedup = 2.0 * one / two
    # Whether Python runs while a batch does, whatever else the machine is doing: the main
    # thread spins in Python while another thread's call runs; the CPU time it gets against the
    # call's own is about 1 when the GIL is released (both compete for the same cores) and about
    # 0 when the call holds it (the main thread waits for the GIL the whole time).
    def python_share_during(call):
        start = threading.Barrier(2)
        done = threading.Event()
        call_cpu = [0.0]

        def timed():
            start.wait()
            begin = time.thread_time()
            call()
            call_cpu[0] = time.thread_time() - begin
            done.set()

        worker = threading.Thread(target=timed)
        worker.start()
        start.wait()
        spin_begin = time.thread_time()
        while not done.is_set():
            pass
        spin_cpu = time.thread_time() - spin_begin
        worker.join()
        return spin_cpu / call_cpu[0]

    python_share = python_share_during(lambda: m.image_to_ground(*batches[0], 0.0, threads=1))
    # The control: list.sort of floats holds the GIL from start to end.
    unsorted = rng.uniform(0.0, 1.0, 2_000_000).tolist()
    control_share = python_share_during(lambda: sorted(unsorted))

    # One point per call (knoten's way), on the frame camera, 20,000 points.
    frame = swath.SensorModel(pathlib.Path(isd_dir) / "messmdis_isd.json")
    nl, ns = frame.image_size
    few = 20_000
    fl, fs = rng.uniform(0.0, nl, few), rng.uniform(0.0, ns, few)
    t_batch = best_seconds(lambda: frame.image_to_ground(fl, fs, 0.0, threads=1))

    def per_point_model():
        for a, b in zip(fl.tolist(), fs.tolist()):
            frame.image_to_ground([a], [b], 0.0, threads=1)

    t_model_loop = best_seconds(per_point_model, 3)
    u = swath.utilities
    isd = json.loads((pathlib.Path(isd_dir) / "messmdis_isd.json").read_text())
    i_s, i_l = u.getFocal2PixelSamples(isd), u.getFocal2PixelLines(isd)
    so, lo = u.getDetectorCenterSample(isd), u.getDetectorCenterLine(isd)
    f = u.getFocalLength(isd)

    def per_point_utilities():
        for a, b in zip(fl.tolist(), fs.tolist()):
            x, y = u.computeDistortedFocalPlaneCoordinates(a, b, so, lo, 1.0, 1.0, 0.0, 0.0, i_s, i_l)
            u.createCameraLookVector(x, y, 1.0, f)

    t_util_loop = best_seconds(per_point_utilities, 3)
    load_after = os.getloadavg()

    host = platform.node()
    text = [
        f"# Python module, {host}",
        "",
        f"`bench/python_bench.py` ({POINTS:,} random pixels at height 0, best of {REPETITIONS}; C++ the best of 3 `swath bench` runs, each the median of {REPETITIONS}; "
        f"load average {load_before[0]:.1f} before, {load_after[0]:.1f} after; {os.cpu_count()} CPUs).",
        "",
        "| call | C++ batch, 1 thread (Mpts/s, swath bench) | Python, threads=1 (Mpts/s) | Python / C++ |",
        "|---|---:|---:|---:|",
        *lines,
        "",
        f"Two Python threads calling image_to_ground (ctx_isd, threads=1 each) at once: "
        f"{speedup:.2f}x one thread ({one:.3f} s for one batch alone, {two:.3f} s for two at once); "
        f"while one call ran, a Python loop on the main thread got {python_share:.2f} s of CPU per "
        f"CPU second of the call (about 1 with the GIL released, about 0 if the call held it; "
        f"{control_share:.2f} during a sorted() of 2e6 floats, which holds it).",
        "",
        f"One point per call, messmdis_isd, {few:,} points: the batch call takes {t_batch * 1e3:.1f} ms; "
        f"a Python loop of image_to_ground with one pixel {t_model_loop:.2f} s "
        f"(batch {t_model_loop / t_batch:.0f}x faster); a loop over swath.utilities doing only "
        f"computeDistortedFocalPlaneCoordinates and createCameraLookVector per point {t_util_loop:.2f} s "
        f"(batch {t_util_loop / t_batch:.0f}x faster, and it does the whole ray).",
        "",
    ]
    out = pathlib.Path(__file__).resolve().parent / "results" / f"python-{host}.md"
    out.write_text("\n".join(text))
    print("\n".join(text))


if __name__ == "__main__":
    main()
