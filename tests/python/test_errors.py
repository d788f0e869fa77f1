"""Bad input gets the exception a NumPy user expects, with a message naming the argument or file;
inputs are never modified; and nothing is left under an output's name when a pipeline fails."""

import json
import os

import numpy as np
import pytest

import swath


@pytest.fixture(scope="module")
def frame(scene):
    return swath.SensorModel(scene / "frame.json")


def test_lengths_that_differ_raise_value_error(frame):
    with pytest.raises(ValueError, match="lines and samples must have the same length, got 3 and 2"):
        frame.image_to_ground([1.0, 2.0, 3.0], [1.0, 2.0])
    with pytest.raises(ValueError, match="heights: expected a scalar or 2 values"):
        frame.image_to_ground([1.0, 2.0], [1.0, 2.0], heights=[0.0, 1.0, 2.0])
    with pytest.raises(ValueError, match="x and y must have the same length"):
        swath.remove_distortion([0.0], [0.0, 1.0], [0.0, 0.0, 0.0], 100.0, swath.DistortionType.RADIAL)


def test_bad_shapes_raise_value_error(frame):
    with pytest.raises(ValueError, match=r"lines: expected a 1-D array, got shape \(2, 2\)"):
        frame.image_to_ground(np.zeros((2, 2)), np.zeros((2, 2)))
    with pytest.raises(ValueError, match="lines: expected a 1-D array"):
        frame.image_to_ground(5.0, 5.0)
    with pytest.raises(ValueError, match=r"xyz: expected shape \(N, 3\), got \(4, 2\)"):
        frame.ground_to_image(np.zeros((4, 2)))
    with pytest.raises(ValueError, match=r"xyz: expected shape \(N, 3\), got \(3,\)"):
        frame.ground_to_image(np.zeros(3))


def test_bad_dtypes_raise_type_error(frame):
    with pytest.raises(TypeError, match="lines: expected real numbers, got dtype complex128"):
        frame.image_to_ground(np.array([1 + 2j]), [1.0])
    with pytest.raises(TypeError, match="samples: expected real numbers, got dtype <U"):
        frame.image_to_ground([1.0], ["a"])
    with pytest.raises(TypeError, match="lines: expected real numbers, got dtype bool"):
        frame.image_to_ground(np.array([True]), [1.0])
    with pytest.raises(TypeError, match="xyz: expected real numbers, got dtype object"):
        frame.ground_to_image(None)
    with pytest.raises(TypeError):
        frame.image_to_ground([1.0], [1.0], threads="two")


def test_bad_thread_counts_raise_value_error(frame):
    with pytest.raises(ValueError, match="threads must be 0 \\(all cores\\) or a positive count, got -1"):
        frame.image_to_ground([1.0], [1.0], threads=-1)


def test_inputs_are_never_modified(frame):
    line = np.array([10.0, 50.0, 90.0])
    sample = np.array([10.0, 40.0, 80.0])
    line.flags.writeable = False  # read-only arrays are fine: nothing writes to them
    keep = line.copy(), sample.copy()
    xyz, _ = frame.image_to_ground(line, sample, heights=100.0)
    xyz_copy = xyz.copy()
    frame.ground_to_image(xyz)
    np.testing.assert_array_equal(line, keep[0])
    np.testing.assert_array_equal(sample, keep[1])
    np.testing.assert_array_equal(xyz, xyz_copy)
    x = np.array([0.5, -1.0])
    y = np.array([0.25, 2.0])
    ux, uy, _ = swath.remove_distortion(x, y, [1e-4, 2e-5, 0.0], 100.0, swath.DistortionType.RADIAL)
    np.testing.assert_array_equal(x, [0.5, -1.0])
    assert ux is not x


def test_missing_and_bad_isds(scene, shared_dir, scratch):
    with pytest.raises(FileNotFoundError) as missing:
        swath.SensorModel(scratch / "no_such_isd.json")
    assert missing.value.filename == str(scratch / "no_such_isd.json")
    with pytest.raises(swath.Error, match="hello.json"):
        swath.SensorModel(shared_dir / "isds" / "hello.json")
    with pytest.raises(swath.Error, match="name_model"):
        swath.SensorModel({"name_model": "USGS_ASTRO_RADAR_MODEL"})
    with pytest.raises(swath.Error, match="is a directory"):
        swath.SensorModel(scratch)
    with pytest.raises(TypeError, match="isd: expected a path"):
        swath.SensorModel(42)
    with open(scene / "frame.json") as f:
        document = json.load(f)
    del document["focal_length_model"]
    with pytest.raises(swath.Error, match="focal_length_model"):
        swath.SensorModel(document)
    document["bad"] = float("nan")
    with pytest.raises(ValueError):
        swath.SensorModel(document)


def test_distortion_parameters(scene):
    with pytest.raises(swath.Error, match="transverse must be of size 20, got: 3"):
        swath.remove_distortion([0.0], [0.0], [0.0, 1.0, 0.0], 100.0, swath.DistortionType.TRANSVERSE)
    with pytest.raises(ValueError, match="distortion_type: no distortion model 42"):
        swath.apply_distortion([0.0], [0.0], [0.0], 100.0, 42)
    with pytest.raises(ValueError, match="coeffs: expected a 1-D array"):
        swath.apply_distortion([0.0], [0.0], [[0.0]], 100.0, swath.DistortionType.RADIAL)


def listing(folder):
    return sorted(os.listdir(folder))


def test_pipeline_errors_leave_nothing(scene, scratch):
    isd = scene / "linescan.json"
    with pytest.raises(FileNotFoundError):
        swath.dem2image(isd, scratch / "no_dem.tif", scratch / "lut.tif")
    with pytest.raises(swath.Error, match="cannot write"):
        swath.dem2image(isd, scene / "dem.tif", scratch / "no" / "such" / "lut.tif")
    with pytest.raises(ValueError, match="type: expected 'Float64' or 'Float32'"):
        swath.dem2image(isd, scene / "dem.tif", scratch / "lut.tif", type="Float16")
    with pytest.raises(ValueError, match="creation_options: 'COMPRESS' is not KEY=VALUE"):
        swath.dem2image(isd, scene / "dem.tif", scratch / "lut.tif", creation_options=["COMPRESS"])
    with pytest.raises(swath.Error):
        swath.dem2image(isd, scene / "dem.tif", scratch / "lut.tif",
                        creation_options={"COMPRESS": "NO_SUCH_CODEC"})
    with pytest.raises(ValueError, match="step: expected 1 or more, got 0"):
        swath.ortho_grid(isd, scratch / "geoloc.tif", step=0)
    with pytest.raises(ValueError, match="height: excluded by dem"):
        swath.ortho_grid(isd, scratch / "geoloc.tif", dem=scene / "dem.tif", height=10.0)
    with pytest.raises(ValueError, match="resampling: expected 'near', 'bilinear' or 'cubic', got 'lanczos'"):
        swath.ortho(isd, scene / "linescan_image.tif", scene / "dem.tif", scratch / "o.tif",
                    resampling="lanczos")
    with pytest.raises(ValueError, match="tr: expected a positive number"):
        swath.ortho(isd, scene / "linescan_image.tif", scene / "dem.tif", scratch / "o.tif", tr=-5.0)
    with pytest.raises(swath.Error, match="bogus:123"):
        swath.ortho(isd, scene / "linescan_image.tif", scene / "dem.tif", scratch / "o.tif",
                    t_srs="bogus:123")
    assert listing(scratch) == []

