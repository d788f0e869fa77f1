"""swath.SensorModel against the C++ engine: the same pixels through the CLI (image2ground and
ground2image, whose CSVs carry 17 significant digits, so that doubles survive bit for bit) on
every ISD of ../shared/isds that swath builds a model for, and on swath synth's scene."""

import json
import os
import pathlib

import numpy as np
import pytest

import swath
from conftest import read_csv, run_swath

SHARED = pathlib.Path(os.environ.get("SWATH_SHARED_DIR", "/nonexistent"))
SHARED_ISDS = sorted((SHARED / "isds").glob("*.json")) if (SHARED / "isds").is_dir() else []


def buildable(path: pathlib.Path) -> bool:
    try:
        swath.SensorModel(path)
        return True
    except swath.Error:
        return False


def pixel_grid(model: swath.SensorModel, seed: int):
    """A 15 x 14 grid over the image, its edges included, and 50 random pixels; heights between
    -1000 and 2000 m."""
    lines, samples = model.image_size
    gl, gs = np.meshgrid(np.linspace(0.0, lines, 15), np.linspace(0.0, samples, 14), indexing="ij")
    rng = np.random.default_rng(seed)
    line = np.concatenate([gl.ravel(), rng.uniform(0.0, lines, 50)])
    sample = np.concatenate([gs.ravel(), rng.uniform(0.0, samples, 50)])
    heights = rng.uniform(-1000.0, 2000.0, line.size)
    return line, sample, heights


def compare_with_cli(program, isd, folder: pathlib.Path, seed: int = 7) -> int:
    model = swath.SensorModel(isd)
    line, sample, heights = pixel_grid(model, seed)
    pixels = folder / "pixels.csv"
    with open(pixels, "w") as f:
        f.write("line,sample,height\n")
        for row in zip(line, sample, heights):
            f.write(",".join(repr(float(v)) for v in row) + "\n")
    run_swath(program, "image2ground", isd, "--in", pixels, "--out", folder / "ground.csv",
              "--threads", 1)
    cli = read_csv(folder / "ground.csv")

    xyz, status = model.image_to_ground(line, sample, heights=heights, threads=2)
    assert xyz.shape == (line.size, 3) and xyz.dtype == np.float64
    assert status.dtype == np.uint8
    np.testing.assert_array_equal(xyz[:, 0], cli["x"])
    np.testing.assert_array_equal(xyz[:, 1], cli["y"])
    np.testing.assert_array_equal(xyz[:, 2], cli["z"])
    assert [str(swath.Status(s)) for s in status] == cli["status"]

    # groundToImage of the CLI's own ground points, through both faces.
    ok = status == swath.Status.OK
    if ok.any():
        write_ground(folder / "ground_ok.csv", xyz[ok])
        run_swath(program, "ground2image", isd, "--in", folder / "ground_ok.csv", "--out",
                  folder / "back.csv", "--threads", 1)
        back = read_csv(folder / "back.csv")
        l2, s2, precision, status2 = model.ground_to_image(xyz[ok], threads=2)
        np.testing.assert_array_equal(l2, back["line"])
        np.testing.assert_array_equal(s2, back["sample"])
        np.testing.assert_array_equal(precision, back["precision"])
        assert [str(swath.Status(s)) for s in status2] == back["status"]
    return int(ok.sum())


def write_ground(path: pathlib.Path, xyz: np.ndarray) -> None:
    with open(path, "w") as f:
        f.write("x,y,z\n")
        for row in xyz:
            f.write(",".join(repr(float(v)) for v in row) + "\n")


@pytest.mark.parametrize("isd", SHARED_ISDS, ids=[p.name for p in SHARED_ISDS])
def test_every_shared_isd_matches_the_cli(isd, shared_dir, swath_program, scratch):
    if not buildable(isd):
        with pytest.raises(swath.Error):
            swath.SensorModel(isd)
        done = run_swath_status(swath_program, "camtest", isd)
        assert done != 0, f"the CLI builds {isd.name} but Python does not"
        return
    compare_with_cli(swath_program, isd, scratch)


def run_swath_status(program, *args) -> int:
    import subprocess

    return subprocess.run([str(program), *map(str, args)], capture_output=True).returncode


def test_enough_shared_isds_build(shared_dir):
    built = [p.name for p in SHARED_ISDS if buildable(p)]
    # The frame and line-scan ISDs of the reference set: at least the ones the README measures.
    for name in ["ctx_isd.json", "messmdis_isd.json", "cassiniiss_isd.json", "toughLroNacLineScan.json"]:
        assert name in built
    assert len(built) >= 15, built


@pytest.mark.parametrize("camera", ["linescan.json", "frame.json"])
def test_synthetic_scene_matches_the_cli(camera, scene, swath_program, scratch):
    ok = compare_with_cli(swath_program, scene / camera, scratch, seed=11)
    assert ok > 200  # every pixel of the scene's cameras sees the body


def test_model_properties(scene):
    with open(scene / "linescan.json") as f:
        document = json.load(f)
    m = swath.SensorModel(scene / "linescan.json")
    assert m.model_name == "USGS_ASTRO_LINE_SCANNER_SENSOR_MODEL" == document["name_model"]
    assert m.kind == "line scanner"
    assert m.image_size == (document["image_lines"], document["image_samples"])
    assert m.radii == (swath.utilities.getSemiMajorRadius(document),
                       swath.utilities.getSemiMinorRadius(document))
    assert str(scene / "linescan.json") in repr(m)
    f = swath.SensorModel(scene / "frame.json")
    assert f.kind == "frame camera" and f.model_name == "USGS_ASTRO_FRAME_SENSOR_MODEL"


def test_a_dict_gives_the_model_of_its_file(scene):
    with open(scene / "frame.json") as f:
        document = json.load(f)
    from_file = swath.SensorModel(scene / "frame.json")
    from_dict = swath.SensorModel(document)
    # NumPy values in the dict are taken as their numbers.
    document["focal2pixel_lines"] = np.asarray(document["focal2pixel_lines"])
    from_numpy_dict = swath.SensorModel(document)
    line, sample, _ = pixel_grid(from_file, 3)
    a, sa = from_file.image_to_ground(line, sample)
    b, sb = from_dict.image_to_ground(line, sample)
    c, sc = from_numpy_dict.image_to_ground(line, sample)
    np.testing.assert_array_equal(a, b)
    np.testing.assert_array_equal(a, c)
    assert from_dict.source == "ISD dict"


def test_heights_scalar_array_and_thread_counts_agree(scene):
    m = swath.SensorModel(scene / "linescan.json")
    line, sample, _ = pixel_grid(m, 5)
    scalar, s1 = m.image_to_ground(line, sample, heights=250.0, threads=1)
    array, s2 = m.image_to_ground(line, sample, heights=np.full(line.size, 250.0), threads=2)
    np.testing.assert_array_equal(scalar, array)
    np.testing.assert_array_equal(s1, s2)
    # The round trip lands back on the pixels.
    l2, s2_, precision, status = m.ground_to_image(scalar)
    assert (status == swath.Status.OK).all()
    assert np.abs(l2 - line).max() < 1e-6 and np.abs(s2_ - sample).max() < 1e-6
    assert (precision < 1e-6).all()


def test_any_real_array_like_is_accepted(scene):
    m = swath.SensorModel(scene / "frame.json")
    line = np.array([10.5, 20.25, 30.0], dtype=np.float32)
    sample = [5, 6, 7]
    expected, _ = m.image_to_ground(line.astype(np.float64), np.array(sample, dtype=np.float64))
    got, _ = m.image_to_ground(line, sample)
    np.testing.assert_array_equal(got, expected)
    # Strided views and C-ordered xyz give the same as their contiguous copies.
    strided, _ = m.image_to_ground(np.repeat(line, 2)[::2], np.array(sample, dtype=np.int16))
    np.testing.assert_array_equal(strided, expected)
    back_f = m.ground_to_image(expected)
    back_c = m.ground_to_image(np.ascontiguousarray(expected))
    back_list = m.ground_to_image(expected.tolist())
    for a, b, c in zip(back_f, back_c, back_list):
        np.testing.assert_array_equal(a, b)
        np.testing.assert_array_equal(a, c)


def test_empty_batches(scene):
    m = swath.SensorModel(scene / "frame.json")
    xyz, status = m.image_to_ground([], [])
    assert xyz.shape == (0, 3) and status.shape == (0,)
    line, sample, precision, status = m.ground_to_image(np.zeros((0, 3)))
    assert line.shape == sample.shape == precision.shape == status.shape == (0,)


def test_nan_points_fail_alone(scene):
    m = swath.SensorModel(scene / "frame.json")
    xyz, status = m.image_to_ground([10.0, np.nan, 30.0], [10.0, 20.0, np.inf])
    assert status[0] == swath.Status.OK
    assert status[1] == swath.Status.INVALID_INPUT and status[2] == swath.Status.INVALID_INPUT
    assert np.isnan(xyz[1:]).all() and np.isfinite(xyz[0]).all()
    ground = np.vstack([xyz[0], [np.nan, 0.0, 0.0]])
    line, sample, precision, status = m.ground_to_image(ground)
    assert status[0] == swath.Status.OK and status[1] == swath.Status.INVALID_INPUT
    assert np.isnan(line[1]) and np.isnan(sample[1])


def test_warnings_are_those_of_swath_info(shared_dir, swath_program):
    for name in ["ctx_isd.json", "messmdis_isd.json", "orbitalFramer.json"]:
        isd = shared_dir / "isds" / name
        if not buildable(isd):
            continue
        m = swath.SensorModel(isd)
        out = run_swath(swath_program, "info", isd).stdout.splitlines()
        start = next(i for i, l in enumerate(out) if l.strip().startswith("warnings"))
        count = int(out[start].split()[-1])
        listed = [l.strip() for l in out[start + 1:start + 1 + count]]
        assert m.warnings == listed
        assert len(m.warnings) == count


def test_status_enum():
    assert swath.Status.OK == 0 and swath.Status.ok is swath.Status.OK
    assert str(swath.Status.NO_INTERSECTION) == "no_intersection"
    assert [s.name for s in swath.Status][:2] == ["OK", "NOT_CONVERGED"]
    assert swath.DistortionType.RADIAL == 0 and swath.DistortionType.KPLOSHADOWCAM == 8
    assert issubclass(swath.Error, RuntimeError)
