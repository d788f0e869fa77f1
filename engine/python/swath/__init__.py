"""swath: planetary camera geometry at raster scale, over NumPy arrays.

    import numpy as np, swath
    m = swath.SensorModel("ctx_isd.json")            # a path, or an ISD as a dict
    xyz, status = m.image_to_ground(lines, samples, heights=0.0)
    line, sample, precision, status = m.ground_to_image(xyz)
    ux, uy, status = swath.remove_distortion(x, y, coeffs, focal_length, swath.DistortionType.RADIAL)
    summary = swath.dem2image("ctx_isd.json", "dem.tif", "lut.tif")   # and ortho_grid, ortho

Batches take 1-D arrays (or (N, 3) for xyz) of any real dtype and return new float64 arrays with a
uint8 status per point (swath.Status values); a failed point is NaN with its status, never an
exception. Contiguous float64 inputs are read in place, and the GIL is released while a batch or
a pipeline runs. swath.utilities has the seed's (USGSCSM Utilities) functions for one point.
"""

import enum as _enum
import sys as _sys

from . import _swath
from ._swath import (
    Error,
    SensorModel,
    __version__,
    apply_distortion,
    dem2image,
    ortho,
    ortho_grid,
    remove_distortion,
    utilities,
)


class Status(_enum.IntEnum):
    """The outcome of one point of a batch; the values of the uint8 status arrays.

    str(status) is the word the CLI writes ('ok', 'not_converged', ...); the lower-case names
    (Status.ok, ...) are aliases of the upper-case members.
    """

    OK = 0
    NOT_CONVERGED = 1
    SINGULAR = 2
    OUT_OF_DOMAIN = 3
    INVALID_INPUT = 4
    NO_INTERSECTION = 5
    ok = 0
    not_converged = 1
    singular = 2
    out_of_domain = 3
    invalid_input = 4
    no_intersection = 5

    def __str__(self) -> str:
        return self.name.lower()


class DistortionType(_enum.IntEnum):
    """The distortion models, in the reference's (and swath's) order; the name is the ISD key's,
    upper case (optical_distortion.radial is RADIAL)."""

    RADIAL = 0
    TRANSVERSE = 1
    KAGUYALISM = 2
    DAWNFC = 3
    LROLROCNAC = 4
    CAHVOR = 5
    LUNARORBITER = 6
    RADTAN = 7
    KPLOSHADOWCAM = 8


def _check_enums_match_engine() -> None:
    # The engine's own lists are the truth; a model or status added there must be added here.
    statuses = [s.name.lower() for s in Status]
    if statuses != list(_swath._status_words):
        raise ImportError(f"swath.Status {statuses} differs from the engine's {_swath._status_words}")
    models = [d.name.lower() for d in DistortionType]
    keys = [k.replace("_", "") for k in _swath._distortion_isd_keys]
    if models != keys:
        raise ImportError(f"swath.DistortionType {models} differs from the engine's {keys}")


_check_enums_match_engine()

_sys.modules[__name__ + ".utilities"] = utilities

__all__ = [
    "DistortionType",
    "Error",
    "SensorModel",
    "Status",
    "apply_distortion",
    "dem2image",
    "ortho",
    "ortho_grid",
    "remove_distortion",
    "utilities",
]
