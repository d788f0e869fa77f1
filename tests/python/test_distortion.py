"""swath.remove_distortion and swath.apply_distortion: every set of the reference's distortion
data (../shared/reference/distortion.json) round trips, the closed-form directions agree with
the reference and with an independent NumPy evaluation, and thread counts do not change a bit."""

import json

import numpy as np
import pytest

import swath


@pytest.fixture(scope="module")
def sets(shared_dir):
    with open(shared_dir / "reference" / "distortion.json") as f:
        return json.load(f)["sets"]


def test_every_reference_set_round_trips(sets):
    assert len(sets) == 15
    for s in sets:
        t = swath.DistortionType[s["type"]]
        p = np.array(s["points"][:221])  # the detector: grid and random points inside
        x, y = p[:, 0], p[:, 1]
        args = (s["coeffs"], s["focalLength"], t)
        tight = {"tolerance": 1e-12}
        dx, dy, st1 = swath.apply_distortion(x, y, *args, desired_precision=1e-12, **tight)
        ux, uy, st2 = swath.remove_distortion(dx, dy, *args, **tight)
        label = f"{s['type']} {s['source'][:30]}"
        if s["source"] == "simpleFramerISD.json":
            # QUIRKS D8: dx = uy and dy = ux, a map whose Jacobian is singular everywhere.
            assert (st2 == swath.Status.SINGULAR).all(), label
            continue
        assert (st1 == swath.Status.OK).all() and (st2 == swath.Status.OK).all(), label
        scale = 1.0 + np.abs(p).max()
        assert np.abs(ux - x).max() <= 1e-10 * scale, label
        assert np.abs(uy - y).max() <= 1e-10 * scale, label


def test_closed_forms_agree_with_the_reference(sets):
    for s in sets:
        if s["type"] not in ("RADIAL", "TRANSVERSE"):
            continue
        p = np.array(s["points"][:221])
        x, y = p[:, 0], p[:, 1]
        ref = s["variants"]["default"]
        if s["type"] == "RADIAL":  # remove is the closed form
            got_x, got_y, st = swath.remove_distortion(x, y, s["coeffs"], s["focalLength"], swath.DistortionType.RADIAL)
            expected = np.array(ref["remove"][:221], dtype=float)
            # The reference leaves r^2 <= 1e-6 mm^2 undistorted (docs/decisions.md): not compared.
            compared = x * x + y * y > 1e-6
        else:  # apply is
            got_x, got_y, st = swath.apply_distortion(x, y, s["coeffs"], s["focalLength"], swath.DistortionType.TRANSVERSE)
            expected = np.array(ref["apply"][:221], dtype=float)
            compared = np.ones(x.size, dtype=bool)
        assert (st == swath.Status.OK).all()
        scale = np.maximum(1.0, np.abs(expected[compared]))
        assert (np.abs(got_x[compared] - expected[compared, 0]) <= 1e-12 * scale[:, 0]).all()
        assert (np.abs(got_y[compared] - expected[compared, 1]) <= 1e-12 * scale[:, 1]).all()


def test_radial_remove_is_the_formula():
    # Independent: u = d (1 - (k0 + k1 r^2 + k2 r^4)), r^2 = dx^2 + dy^2 (radial.h, USGSCSM).
    rng = np.random.default_rng(1)
    x, y = rng.uniform(-20, 20, 1000), rng.uniform(-20, 20, 1000)
    k = [-0.0073, 2.8e-5, 1.1e-8]
    r2 = x * x + y * y
    dr = k[0] + k[1] * r2 + k[2] * r2 * r2
    ux, uy, st = swath.remove_distortion(x, y, k, 352.9, swath.DistortionType.RADIAL)
    assert (st == swath.Status.OK).all()
    np.testing.assert_allclose(ux, x * (1 - dr), rtol=1e-14, atol=1e-14)
    np.testing.assert_allclose(uy, y * (1 - dr), rtol=1e-14, atol=1e-14)


def test_threads_and_dtypes_do_not_change_a_bit():
    rng = np.random.default_rng(2)
    n = 100_000  # several of the executor's slices
    x, y = rng.uniform(-7, 7, n), rng.uniform(-7, 7, n)
    coeffs = np.zeros(20)
    coeffs[1], coeffs[12] = 1.0, 1.0
    coeffs[3], coeffs[15] = 1e-4, -2e-4
    one = swath.remove_distortion(x, y, coeffs, 549.5, swath.DistortionType.TRANSVERSE, threads=1)
    two = swath.remove_distortion(x, y, coeffs, 549.5, swath.DistortionType.TRANSVERSE, threads=2)
    for a, b in zip(one, two):
        np.testing.assert_array_equal(a, b)
    x32 = x.astype(np.float32)
    a = swath.apply_distortion(x32, y, [1e-4], 100.0, swath.DistortionType.DAWNFC)
    b = swath.apply_distortion(x32.astype(np.float64), y, [1e-4], 100.0, swath.DistortionType.DAWNFC)
    for u, v in zip(a, b):
        np.testing.assert_array_equal(u, v)


def test_points_without_a_solution_get_nan_and_a_status():
    # LROLROCNAC's remove has no solution where 1 + k dy^2 = 0 (k < 0): dy = 1/sqrt(-k).
    k = -1e-2
    ux, uy, st = swath.remove_distortion([0.0, 0.0], [1.0, 1.0 / np.sqrt(-k)], [k], 699.6,
                                         swath.DistortionType.LROLROCNAC)
    assert st[0] == swath.Status.OK and np.isfinite(ux[0])
    assert st[1] != swath.Status.OK and np.isnan(ux[1]) and np.isnan(uy[1])
