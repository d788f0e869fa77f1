"""Checked by mypy --strict against the package's stubs (ctest python.mypy_stubs): the README's
example and every binding as a user would call them."""

import numpy as np
import numpy.typing as npt

import swath
from swath import utilities


def example(isd: str, dem: str, lut: str) -> float:
    m = swath.SensorModel(isd)
    lines, samples = m.image_size
    name: str = m.model_name
    line = np.linspace(0.0, lines, 10)
    sample = np.linspace(0.0, samples, 10)
    xyz, status = m.image_to_ground(line, sample, heights=0.0, threads=0)
    back_line, back_sample, precision, status2 = m.ground_to_image(xyz, threads=0)
    ok: npt.NDArray[np.bool_] = status2 == swath.Status.OK
    coeffs = [1e-4, 0.0, 0.0]
    ux, uy, st = swath.remove_distortion(line, sample, coeffs, 100.0, swath.DistortionType.RADIAL)
    dx, dy, st = swath.apply_distortion(ux, uy, coeffs, 100.0, swath.DistortionType.RADIAL)
    summary = swath.dem2image(isd, dem, lut, threads=0, creation_options={"COMPRESS": "LZW"})
    swath.ortho_grid(m, "geoloc.tif", dem=dem, step=4)
    swath.ortho(m, "image.tif", dem, "ortho.tif", tr=6.0, t_srs="IAU_2015:49935",
                resampling="cubic", progress=lambda f, msg: None)
    warnings: list[str] = m.warnings
    x, y = utilities.computeDistortedFocalPlaneCoordinates(
        1.0, 2.0, 0.0, 0.0, 1.0, 1.0, 0.0, 0.0, [0.0, 1.0, 0.0], [0.0, 0.0, 1.0])
    elevation: float = utilities.computeEllipsoidElevation(
        1.0, 2.0, 3.0, 10.0, 9.0)
    try:
        swath.SensorModel({"name_model": "none"})
    except swath.Error as e:
        name = str(e)
    pixels: int = summary["pixels"]
    return float(precision[ok].sum()) + x + y + elevation + len(name) + pixels + len(warnings) \
        + float(back_line[0] + back_sample[0] + dx[0] + dy[0] + st[0] + status[0])
