"""Contiguous float64 inputs are read in place: NumPy reports its buffers to tracemalloc, so the
memory a call allocates is that of its outputs alone, while inputs that must be converted (float32,
strided, C-ordered xyz) cost one converted copy each."""

import tracemalloc

import numpy as np
import pytest

import swath

N = 200_000
MB = 8 * N  # bytes of one float64 array of N


@pytest.fixture(scope="module")
def frame(scene):
    return swath.SensorModel(scene / "frame.json")


def peak_bytes(call):
    tracemalloc.start()
    tracemalloc.reset_peak()
    base = tracemalloc.get_traced_memory()[0]
    results = call()
    peak = tracemalloc.get_traced_memory()[1] - base
    tracemalloc.stop()
    del results
    return peak


def test_image_to_ground_reads_float64_in_place(frame):
    lines, samples = frame.image_size
    rng = np.random.default_rng(0)
    line = rng.uniform(0, lines, N)
    sample = rng.uniform(0, samples, N)
    outputs = 3 * MB + N  # xyz and status
    in_place = peak_bytes(lambda: frame.image_to_ground(line, sample))
    assert in_place < outputs + MB // 4, in_place
    converted = peak_bytes(lambda: frame.image_to_ground(line.astype(np.float32), sample[::1]))
    # The float32 array itself (half an MB unit) and its float64 conversion.
    assert converted > outputs + MB, converted


def test_ground_to_image_reads_fortran_xyz_in_place(frame):
    lines, samples = frame.image_size
    rng = np.random.default_rng(1)
    xyz, _ = frame.image_to_ground(rng.uniform(0, lines, N), rng.uniform(0, samples, N))
    assert xyz.flags.f_contiguous
    outputs = 3 * MB + N  # line, sample, precision and status
    in_place = peak_bytes(lambda: frame.ground_to_image(xyz))
    assert in_place < outputs + MB // 4, in_place
    c_ordered = np.ascontiguousarray(xyz)
    gathered = peak_bytes(lambda: frame.ground_to_image(c_ordered))
    assert gathered > outputs + 2 * MB, gathered  # the columns gathered once


def test_distortion_reads_float64_in_place():
    rng = np.random.default_rng(2)
    x, y = rng.uniform(-5, 5, N), rng.uniform(-5, 5, N)
    in_place = peak_bytes(lambda: swath.remove_distortion(x, y, [1e-3, 1e-5, 0.0], 100.0,
                                                          swath.DistortionType.RADIAL))
    assert in_place < 2 * MB + N + MB // 4, in_place
