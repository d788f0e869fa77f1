"""swath.dem2image, swath.ortho_grid and swath.ortho write the files the CLI writes (pixels,
geotransform, SRS and metadata), read back with GDAL's Python bindings; progress and
cancellation reach Python."""

import numpy as np
import pytest
from osgeo import gdal

import swath
from conftest import run_swath

gdal.UseExceptions()


def raster(path):
    ds = gdal.Open(str(path))
    bands = [ds.GetRasterBand(i + 1) for i in range(ds.RasterCount)]
    return {
        "size": (ds.RasterXSize, ds.RasterYSize),
        "geotransform": ds.GetGeoTransform(),
        "srs": ds.GetProjection(),
        "metadata": ds.GetMetadata(),
        "bands": [b.ReadAsArray() for b in bands],
        "descriptions": [b.GetDescription() for b in bands],
        "nodata": [b.GetNoDataValue() for b in bands],
        "types": [b.DataType for b in bands],
    }


def assert_same_raster(a, b):
    ra, rb = raster(a), raster(b)
    for key in ["size", "geotransform", "srs", "metadata", "descriptions", "types"]:
        assert ra[key] == rb[key], key
    np.testing.assert_array_equal(np.array(ra["nodata"], dtype=float), np.array(rb["nodata"], dtype=float))
    for x, y in zip(ra["bands"], rb["bands"]):
        np.testing.assert_array_equal(x, y)
    return ra


@pytest.mark.parametrize("camera", ["linescan.json", "frame.json"])
def test_dem2image_writes_the_cli_file(camera, scene, swath_program, scratch):
    (scratch / "cli").mkdir()
    (scratch / "py").mkdir()
    run_swath(swath_program, "dem2image", scene / camera, scene / "dem.tif", scratch / "cli" / "lut.tif",
              "--threads", 2, "--quiet")
    summary = swath.dem2image(str(scene / camera), scene / "dem.tif", scratch / "py" / "lut.tif", threads=2)
    r = assert_same_raster(scratch / "cli" / "lut.tif", scratch / "py" / "lut.tif")
    assert summary["pixels"] == r["size"][0] * r["size"][1]
    assert summary["valid"] == int(np.isfinite(r["bands"][0]).sum()) > 0
    assert summary["valid"] + summary["dem_nodata"] + summary["outside_image"] + summary["model_failed"] \
        == summary["pixels"]
    assert summary["threads"] == 2 and summary["warnings"] == []

    # A SensorModel, Float32 and a nodata value: as the CLI's --type and --nodata.
    run_swath(swath_program, "dem2image", scene / camera, scene / "dem.tif", scratch / "cli" / "lut32.tif",
              "--type", "Float32", "--nodata", -1, "--co", "COMPRESS=LZW", "--quiet")
    swath.dem2image(swath.SensorModel(scene / camera), scene / "dem.tif", scratch / "py" / "lut32.tif",
                    type="Float32", nodata=-1.0, creation_options={"COMPRESS": "LZW"})
    # The model given as an object has no file name for the metadata: compare the rest.
    a, b = raster(scratch / "cli" / "lut32.tif"), raster(scratch / "py" / "lut32.tif")
    for x, y in zip(a["bands"], b["bands"]):
        np.testing.assert_array_equal(x, y)
    assert a["nodata"] == b["nodata"] == [-1.0, -1.0]


def test_ortho_grid_writes_the_cli_files(scene, swath_program, scratch):
    (scratch / "cli").mkdir()
    (scratch / "py").mkdir()
    isd = scene / "linescan.json"
    run_swath(swath_program, "ortho-grid", isd, scratch / "cli" / "geoloc.tif", "--dem", scene / "dem.tif",
              "--image", scene / "linescan_image.tif", "--step", 4, "--quiet")
    summary = swath.ortho_grid(isd, scratch / "py" / "geoloc.tif", dem=scene / "dem.tif",
                               image=scene / "linescan_image.tif", step=4)
    r = assert_same_raster(scratch / "cli" / "geoloc.tif", scratch / "py" / "geoloc.tif")
    assert (summary["columns"], summary["rows"]) == r["size"]
    assert summary["points"]["ok"] + sum(v for k, v in summary["points"].items() if k != "ok") \
        == summary["columns"] * summary["rows"]
    assert summary["vrt"] == str(scratch / "py" / "geoloc.vrt")
    cli_vrt = (scratch / "cli" / "geoloc.vrt").read_text().replace(str(scratch / "cli"), "DIR")
    py_vrt = (scratch / "py" / "geoloc.vrt").read_text().replace(str(scratch / "py"), "DIR")
    assert cli_vrt == py_vrt
    # On the ellipsoid at a height, no image.
    run_swath(swath_program, "ortho-grid", isd, scratch / "cli" / "h.tif", "--height", 150, "--quiet")
    summary = swath.ortho_grid(isd, scratch / "py" / "h.tif", height=150.0)
    assert summary["vrt"] is None
    assert_same_raster(scratch / "cli" / "h.tif", scratch / "py" / "h.tif")


@pytest.mark.parametrize("options", [[], ["-r", "cubic", "--tr", "40"]])
def test_ortho_writes_the_cli_file(options, scene, swath_program, scratch):
    (scratch / "cli").mkdir()
    (scratch / "py").mkdir()
    isd = scene / "frame.json"
    run_swath(swath_program, "ortho", isd, scene / "frame_image.tif", scene / "dem.tif",
              scratch / "cli" / "ortho.tif", *options, "--quiet")
    kwargs = {"resampling": "cubic", "tr": 40.0} if options else {}
    summary = swath.ortho(isd, scene / "frame_image.tif", scene / "dem.tif", scratch / "py" / "ortho.tif",
                          threads=2, **kwargs)
    r = assert_same_raster(scratch / "cli" / "ortho.tif", scratch / "py" / "ortho.tif")
    assert (summary["width"], summary["height"]) == r["size"]
    assert summary["geotransform"] == r["geotransform"]
    assert summary["valid"] == int(np.isfinite(r["bands"][0]).sum()) > 0


@pytest.mark.parametrize("command", ["dem2image", "ortho-grid", "ortho"])
def test_tile_skip_existing_and_error_threshold_are_the_cli_flags(command, scene, swath_program, scratch):
    (scratch / "cli").mkdir()
    (scratch / "py").mkdir()
    isd, dem, image = scene / "linescan.json", scene / "dem.tif", scene / "linescan_image.tif"
    # Blocks of 16 rows: ortho-grid's 64 rows make four row bands, two a part; dem2image's and
    # ortho's tiles take 65,536 pixels at least, the scene's whole grid, a part of one.
    tile = "1/2" if command == "ortho-grid" else "0/1"
    flags = ["--tile", tile, "--error-threshold", 0.5, "-co", "BLOCKXSIZE=16", "-co", "BLOCKYSIZE=16",
             "--quiet"]
    kwargs = {"tile": tile, "error_threshold": 0.5,
              "creation_options": {"BLOCKXSIZE": 16, "BLOCKYSIZE": 16}}
    if command == "dem2image":
        run_swath(swath_program, command, isd, dem, scratch / "cli" / "out.tif", *flags)
        call = lambda **k: swath.dem2image(isd, dem, scratch / "py" / "out.tif", **{**kwargs, **k})
    elif command == "ortho-grid":
        run_swath(swath_program, command, isd, scratch / "cli" / "out.tif", "--dem", dem, *flags)
        call = lambda **k: swath.ortho_grid(isd, scratch / "py" / "out.tif", dem=dem, **{**kwargs, **k})
    else:
        run_swath(swath_program, command, isd, image, dem, scratch / "cli" / "out.tif", *flags)
        call = lambda **k: swath.ortho(isd, image, dem, scratch / "py" / "out.tif", **{**kwargs, **k})
    summary = call()
    r = assert_same_raster(scratch / "cli" / "out.tif", scratch / "py" / "out.tif")
    assert summary["part_rows"] == r["size"][1]
    assert summary["first_row"] == (32 if command == "ortho-grid" else 0)
    assert summary["error_threshold"] == 0.5 and summary["interpolated"] > 0
    assert 0.0 < summary["largest_checked_error_px"] <= 0.25
    assert not summary["skipped"]
    # Again with skip_existing: the complete part is left alone.
    before = (scratch / "py" / "out.tif").stat().st_mtime_ns
    assert call(skip_existing=True)["skipped"]
    assert (scratch / "py" / "out.tif").stat().st_mtime_ns == before
    with pytest.raises(swath.Error, match="tile 2/2"):
        call(tile="2/2")
    with pytest.raises(ValueError, match="error_threshold"):
        call(error_threshold=-1.0)


def test_progress_is_reported_and_can_cancel(scene, scratch):
    seen = []
    swath.dem2image(scene / "linescan.json", scene / "dem.tif", scratch / "lut.tif",
                    progress=lambda fraction, message: seen.append(fraction))
    assert seen and seen[-1] == 1.0 and seen == sorted(seen)

    with pytest.raises(swath.Error, match="cancel"):
        swath.dem2image(scene / "linescan.json", scene / "dem.tif", scratch / "cancelled.tif",
                        progress=lambda fraction, message: fraction < 0.3)
    assert not (scratch / "cancelled.tif").exists()

    def interrupt(fraction, message):
        if fraction > 0.0:
            raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        swath.ortho(scene / "frame.json", scene / "frame_image.tif", scene / "dem.tif",
                    scratch / "interrupted.tif", progress=interrupt)
    assert sorted(p.name for p in scratch.iterdir()) == ["lut.tif"]
