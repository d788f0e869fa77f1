# Type stubs of the compiled bindings (engine/python/src); checked by mypy in ctest -L python.
import os
from typing import Any, Callable, Mapping, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

from . import utilities as utilities

__version__: str
_status_words: list[str]
_distortion_isd_keys: list[str]

_Path = Union[str, "os.PathLike[str]"]
_Isd = Union[_Path, Mapping[str, Any]]
_Floats = npt.NDArray[np.float64]
_Statuses = npt.NDArray[np.uint8]
_Progress = Optional[Callable[[float, str], Optional[bool]]]
_CreationOptions = Union[None, Mapping[str, object], Sequence[str]]

class Error(RuntimeError): ...

class SensorModel:
    def __init__(self, isd: _Isd) -> None: ...
    @property
    def model_name(self) -> str: ...
    @property
    def kind(self) -> str: ...
    @property
    def image_size(self) -> Tuple[int, int]: ...
    @property
    def radii(self) -> Tuple[float, float]: ...
    @property
    def source(self) -> str: ...
    @property
    def warnings(self) -> list[str]: ...
    def image_to_ground(
        self,
        lines: npt.ArrayLike,
        samples: npt.ArrayLike,
        heights: npt.ArrayLike = 0.0,
        threads: int = 0,
    ) -> Tuple[_Floats, _Statuses]: ...
    def ground_to_image(
        self, xyz: npt.ArrayLike, threads: int = 0
    ) -> Tuple[_Floats, _Floats, _Floats, _Statuses]: ...

def remove_distortion(
    x: npt.ArrayLike,
    y: npt.ArrayLike,
    coeffs: npt.ArrayLike,
    focal_length: float,
    distortion_type: int,
    tolerance: float = 1e-6,
    max_iterations: int = 50,
    threads: int = 0,
) -> Tuple[_Floats, _Floats, _Statuses]: ...
def apply_distortion(
    ux: npt.ArrayLike,
    uy: npt.ArrayLike,
    coeffs: npt.ArrayLike,
    focal_length: float,
    distortion_type: int,
    desired_precision: float = 1e-6,
    tolerance: float = 1e-6,
    max_iterations: int = 50,
    threads: int = 0,
) -> Tuple[_Floats, _Floats, _Statuses]: ...
def dem2image(
    isd: Union[SensorModel, _Isd],
    dem: _Path,
    out: _Path,
    *,
    threads: int = 0,
    type: str = "Float64",
    nodata: float = ...,
    creation_options: _CreationOptions = None,
    error_threshold: float = 0.0,
    tile: Optional[str] = None,
    skip_existing: bool = False,
    progress: _Progress = None,
) -> dict[str, Any]: ...
def ortho_grid(
    isd: Union[SensorModel, _Isd],
    out: _Path,
    *,
    dem: Optional[_Path] = None,
    height: float = 0.0,
    image: Optional[_Path] = None,
    vrt: Optional[_Path] = None,
    step: int = 1,
    creation_options: _CreationOptions = None,
    threads: int = 0,
    error_threshold: float = 0.0,
    tile: Optional[str] = None,
    skip_existing: bool = False,
    progress: _Progress = None,
) -> dict[str, Any]: ...
def ortho(
    isd: Union[SensorModel, _Isd],
    image: _Path,
    dem: _Path,
    out: _Path,
    *,
    tr: Optional[float] = None,
    t_srs: Optional[str] = None,
    resampling: str = "bilinear",
    nodata: Optional[float] = None,
    creation_options: _CreationOptions = None,
    threads: int = 0,
    error_threshold: float = 0.0,
    tile: Optional[str] = None,
    skip_existing: bool = False,
    progress: _Progress = None,
) -> dict[str, Any]: ...
