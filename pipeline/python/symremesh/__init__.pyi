# Type stub of the package symremesh (pipeline/python/symremesh/__init__.py).
from os import PathLike
from typing import Any, Callable, Iterable, Literal, Optional, Sequence, Union

import numpy as np
import numpy.typing as npt

__version__: str

class Error(Exception): ...
class InputError(Error, ValueError): ...
class OutputError(Error, OSError): ...

_Path = Union[str, PathLike[str]]
_Progress = Optional[Callable[[str, float], Any]]
_PlaneLike = Union["Plane", dict[str, Any], Sequence[float]]
_Planes = Union[None, Literal["detect"], _Path, _PlaneLike, Iterable[_PlaneLike]]

class Plane:
    normal: tuple[float, float, float]
    offset: float
    score: float
    support: float
    residual: float
    strength: float
    def __init__(self, normal: Sequence[float], offset: float = ..., score: float = ..., support: float = ...,
                 residual: float = ..., strength: float = ...) -> None: ...
    @classmethod
    def from_dict(cls, d: dict[str, Any]) -> Plane: ...
    def to_dict(self) -> dict[str, Any]: ...

class Result:
    vertices: npt.NDArray[np.float64]
    faces: npt.NDArray[np.int32]
    proxy_of_face: npt.NDArray[np.int32]
    report: dict[str, Any]
    planes: list[Plane]

def detect(vertices: npt.ArrayLike, triangles: npt.ArrayLike, /, *, progress: _Progress = ..., grid: int = ...,
           max_planes: int = ..., threads: int = ..., report: str = ..., planes_out: str = ...,
           force: bool = ...) -> list[Plane]: ...
def remesh(vertices: npt.ArrayLike, triangles: npt.ArrayLike, /, planes: _Planes = ..., *, progress: _Progress = ...,
           proxies: int = ..., faces: int = ..., error: float = ...,
           symmetry: Union[Literal["auto", "off"], float] = ..., iterations: int = ..., alpha: float = ...,
           seed: int = ..., support_distance: float = ..., mirror_tolerance: float = ..., chord_error: float = ...,
           fit_iterations: int = ..., grid: int = ..., max_planes: int = ..., threads: int = ...,
           report: str = ..., planes_out: str = ..., proxy_map: str = ..., render: str = ...,
           force: bool = ...) -> Result: ...
def run(path: _Path, output: _Path, *, planes: _Planes = ..., progress: _Progress = ..., **options: Any) -> Result: ...
def load(path: _Path) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.int32], dict[str, np.ndarray]]: ...
def save(path: _Path, vertices: npt.ArrayLike, triangles: npt.ArrayLike, /, *, force: bool = ...,
         face_ids: Optional[npt.ArrayLike] = ..., face_id_name: str = ..., face_colors: Optional[npt.ArrayLike] = ...,
         vertex_values: Optional[npt.ArrayLike] = ..., vertex_value_name: str = ...,
         vertex_colors: Optional[npt.ArrayLike] = ...) -> None: ...
def evaluate(vertices: npt.ArrayLike, triangles: npt.ArrayLike, result_vertices: npt.ArrayLike,
             result_triangles: npt.ArrayLike, /, planes: Iterable[_PlaneLike] = ..., *, samples: int = ..., seed: int = ...,
             pair_tolerance: float = ..., support_distance: float = ..., threads: int = ...) -> dict[str, Any]: ...
