"""swath.utilities: the seed's functions one point at a time, against the reference's own
outputs (../shared/reference/utilities.json) and, for the ISD getters, against the engine's
model of the same ISD."""

import json

import numpy as np
import pytest

import swath
from swath import utilities as u


@pytest.fixture(scope="module")
def functions(shared_dir):
    with open(shared_dir / "reference" / "utilities.json") as f:
        return json.load(f)["functions"]


def number(v):
    return {"NaN": np.nan, "Infinity": np.inf, "-Infinity": -np.inf}.get(v, v) if isinstance(v, str) else v


def cases(functions, name):
    out = [c for c in functions[name]["cases"] if "outputs" in c and "undefined" not in c.get("tags", [])]
    assert out, name
    return out


def close(expected, got, rtol=1e-12):
    expected = np.asarray([number(v) for v in np.ravel(expected)], dtype=float)
    got = np.ravel(np.asarray(got, dtype=float))
    both_nan = np.isnan(expected) & np.isnan(got)
    ok = both_nan | (np.abs(expected - got) <= rtol * np.maximum(1.0, np.abs(expected)))
    return bool(ok.all())


def test_focal_plane_functions(functions):
    for c in cases(functions, "computeDistortedFocalPlaneCoordinates"):
        i = c["inputs"]
        x, y = u.computeDistortedFocalPlaneCoordinates(
            i["line"], i["sample"], i["sampleOrigin"], i["lineOrigin"], i["sampleSumming"],
            i["lineSumming"], i["startingSample"], i["startingLine"], i["iTransS"], i["iTransL"])
        assert close([c["outputs"]["distortedX"], c["outputs"]["distortedY"]], [x, y]), c["id"]
    for c in cases(functions, "computePixel"):
        i = c["inputs"]
        if any(isinstance(i[k], str) for k in ("sampleSumming", "lineSumming")):
            continue
        if i["sampleSumming"] == 0 or i["lineSumming"] == 0:
            continue  # docs/decisions.md: NaN where the reference gives infinities
        line, sample = u.computePixel(
            i["distortedX"], i["distortedY"], i["sampleOrigin"], i["lineOrigin"], i["sampleSumming"],
            i["lineSumming"], i["startingSample"], i["startingLine"], i["iTransS"], i["iTransL"])
        assert close([c["outputs"]["line"], c["outputs"]["sample"]], [line, sample]), c["id"]


def test_polynomials_vectors_units_and_geotransforms(functions):
    for c in cases(functions, "evaluatePolynomial"):
        assert close(c["outputs"]["value"], u.evaluatePolynomial(c["inputs"]["coeffs"], c["inputs"]["x"]))
    for c in cases(functions, "evaluatePolynomialDerivative"):
        assert close(c["outputs"]["value"],
                     u.evaluatePolynomialDerivative(c["inputs"]["coeffs"], c["inputs"]["x"]))
    for name, f in [("dot", u.dot), ("cross", u.cross), ("projection", u.projection)]:
        for c in cases(functions, name):
            i = c["inputs"]
            v1, v2 = [number(v) for v in i["v1"]], [number(v) for v in i["v2"]]
            if not (np.isfinite(v1).all() and np.isfinite(v2).all()) or max(map(abs, v1 + v2)) > 1e100 \
                    or 0 < max(map(abs, v1 + v2)) < 1e-100:
                continue  # docs/decisions.md: swath scales where the reference over- or underflows
            assert close(c["outputs"]["value"], f(v1, v2)), (name, c["id"])
    for c in cases(functions, "metric_conversion"):
        i = c["inputs"]
        val = number(i["val"])
        got = u.metric_conversion(val, i["from"]) if i["to"].startswith("default") \
            else u.metric_conversion(val, i["from"], i["to"])
        assert close(c["outputs"]["value"], got), c["id"]
    for c in cases(functions, "ephemTimeToCalendarTime"):
        got, ref = u.ephemTimeToCalendarTime(c["inputs"]["ephemTime"]), c["outputs"]["value"]
        # QUIRKS U13: the reference is one second early just before a leap second.
        near_leap = got[5:16] in ("06-30T23:59", "12-31T23:59")
        one_early = got[:16] == ref[:16] and int(got[17:19]) - int(ref[17:19]) == 1
        leap_itself = got[17:19] == "60" and ref[11:19] == "00:00:00"
        assert got == ref or (near_leap and (one_early or leap_itself)), (got, ref)
    for c in cases(functions, "pixelToMeter"):
        i = c["inputs"]
        gt, line, sample = i["geoTransform"], i["line"], i["sample"]
        expected = c["outputs"]["value"]
        if gt[2] != 0 or gt[4] != 0:  # QUIRKS U14: the reference ignores the rotation terms
            expected = [gt[3] + sample * gt[4] + line * gt[5], gt[0] + sample * gt[1] + line * gt[2]]
        assert close(expected, u.pixelToMeter(line, sample, gt)), c["id"]


def test_lagrange_and_look_vectors(functions):
    for c in cases(functions, "lagrangeInterp"):
        i = c["inputs"]
        if i["i_order"] % 2 or i["i_order"] < 2 or "valueArray" not in i or i["delTime"] == 0:
            continue  # QUIRKS U6 and docs/decisions.md
        got = u.lagrangeInterp(i["numTime"], i["valueArray"], i["startTime"], i["delTime"], i["time"],
                               i["vectorLength"], i["i_order"])
        expected = c["outputs"].get("valueVector", c["outputs"].get("value"))
        assert close(expected, got, 1e-10), c["id"]
    with pytest.raises(ValueError, match="valueArray: expected numTime x vectorLength values"):
        u.lagrangeInterp(10, [1.0, 2.0], 0.0, 1.0, 0.5, 3, 2)
    look = u.createCameraLookVector(0.0, 0.0, 1.0, 100.0)
    assert look == (-0.0, -0.0, -1.0) or look == (0.0, 0.0, -1.0)


def test_root_finders_take_python_callables():
    root = u.brentRoot(0.0, 2.0, lambda x: x * x - 2.0)
    assert abs(root - np.sqrt(2.0)) < 1e-9
    with pytest.raises(ValueError):
        u.brentRoot(2.0, 3.0, lambda x: x * x - 2.0)
    assert abs(u.polynomialRoot([-2.0, 0.0, 1.0], 1.0) - np.sqrt(2.0)) < 1e-9
    # Newton on (x + 0.1 x^3, y): the undistorted point of (1.1, 0.5) is (1, 0.5).
    ux, uy = u.newtonRaphson(
        1.1, 0.5, [], 0, 1e-12,
        lambda x, y, c: (x + 0.1 * x ** 3, y),
        lambda x, y, c: (1.0 + 0.3 * x * x, 0.0, 0.0, 1.0))
    assert abs(ux - 1.0) < 1e-10 and abs(uy - 0.5) < 1e-12


def test_getters_agree_with_the_model(scene):
    with open(scene / "linescan.json") as f:
        isd = json.load(f)
    m = swath.SensorModel(isd)
    assert (u.getTotalLines(isd), u.getTotalSamples(isd)) == m.image_size
    assert u.getSensorModelName(isd) == m.model_name
    assert u.getDistortionModel(isd) == swath.DistortionType.RADIAL
    assert len(u.getSensorOrientations(isd)) % 4 == 0
    warnings: list = []
    assert u.getFocalLength({}, warnings) == 0.0
    assert len(warnings) == 1 and "getFocalLength" in warnings[0]
    assert u.getDistortionModel(1) == swath.DistortionType.RADIAL  # ALE's numbering
    with pytest.raises(TypeError, match="warnings: expected None or a list"):
        u.getFocalLength(isd, "not a list")


def test_getters_agree_with_the_reference(shared_dir):
    with open(shared_dir / "reference" / "isd_getters.json") as f:
        reference = json.load(f)["isds"]
    compared = 0
    for name, entry in reference.items():
        path = shared_dir / "isds" / name
        try:
            with open(path) as f:
                isd = json.load(f)
        except (OSError, ValueError):
            continue
        for getter in ["getTotalLines", "getTotalSamples", "getFocalLength", "getSensorModelName",
                       "getDetectorCenterLine", "getCenterTime"]:
            ref = entry["getters"].get(getter)
            if ref is None or "error" in ref or ref.get("value") is None or isinstance(ref["value"], dict):
                continue
            got = getattr(u, getter)(isd)
            assert got == number(ref["value"]) or close(ref["value"], got), (name, getter)
            compared += 1
    assert compared > 100


def test_rotations():
    m = u.calculateRotationMatrixFromQuaternions([0.0, 0.0, np.sin(np.pi / 8), np.cos(np.pi / 8)])
    np.testing.assert_allclose(m, [[np.sqrt(0.5), -np.sqrt(0.5), 0], [np.sqrt(0.5), np.sqrt(0.5), 0], [0, 0, 1]],
                               atol=1e-15)
    q = u.applyRotationToQuatVec([1.0, 0.0, 0.0, 0.0], [0.0, 0.0, 0.0, 1.0])
    assert q == [0.0, 0.0, 0.0, 1.0]
    xyz = u.applyRotationTranslationToXyzVec([1.0, 0.0, 0.0, 0.0], [1.0, 2.0, 3.0], [1.0, 1.0, 1.0])
    assert xyz == [2.0, 3.0, 4.0]
