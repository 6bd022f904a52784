"""symremesh: symmetry-aware mesh simplification on numpy arrays (docs/python.md).

Meshes are a float array of vertices (n, 3) and an integer array of triangles (m, 3), as trimesh
(``mesh.vertices``, ``mesh.faces``) and Open3D (``np.asarray(mesh.vertices)``,
``np.asarray(mesh.triangles)``) hand them over. Keyword options have the CLI's names with ``_``
for ``-`` (``max_planes`` for ``--max-planes``) and the same defaults and checks.

Errors: ValueError for a bad option or array; InputError (a ValueError too) for an unusable mesh or
file; OutputError (an OSError too) for an output that cannot be written; Error for the rest.
"""

from __future__ import annotations

import os

from . import _symremesh
from ._symremesh import Error, InputError, OutputError

__all__ = ["Plane", "Result", "detect", "remesh", "run", "load", "save", "evaluate",
           "Error", "InputError", "OutputError"]
__version__ = "0.1.0"


class Plane:
    """A symmetry plane {x : normal . x = offset} with detect's measures.

    ``score`` is the symmetry transform's value in [0, 1], ``support`` the fraction of the surface
    area the reflection maps onto the surface, ``residual`` the RMS residual of the supported
    samples (fraction of the bounding-box diagonal), ``strength`` detect's ranking measure.
    ``Plane.from_dict`` / ``to_dict`` convert from/to an entry of a planes file
    (docs/planes-file.md).
    """

    __slots__ = ("normal", "offset", "score", "support", "residual", "strength")

    def __init__(self, normal, offset=0.0, score=1.0, support=1.0, residual=0.0, strength=1.0):
        checked = _symremesh.check_planes([{"normal": [float(c) for c in normal], "offset": float(offset),
                                            "score": float(score), "support": float(support),
                                            "residual": float(residual), "strength": float(strength)}])[0]
        self.normal = tuple(checked["normal"])
        self.offset = checked["offset"]
        self.score = checked["score"]
        self.support = checked["support"]
        self.residual = checked["residual"]
        self.strength = checked["strength"]

    @classmethod
    def from_dict(cls, d):
        """The plane of a planes-file entry ({"normal": [nx, ny, nz], "offset": d, ...})."""
        if not isinstance(d, dict) or "normal" not in d or "offset" not in d:
            raise ValueError("a plane needs 'normal' and 'offset': %r" % (d,))
        return cls(d["normal"], d["offset"], d.get("score", 1.0), d.get("support", 1.0),
                   d.get("residual", 0.0), d.get("strength", 1.0))

    def to_dict(self):
        """The planes-file entry of this plane."""
        return {"normal": list(self.normal), "offset": self.offset, "score": self.score,
                "strength": self.strength, "support": self.support, "residual": self.residual}

    def __eq__(self, other):
        return isinstance(other, Plane) and self.to_dict() == other.to_dict()

    def __repr__(self):
        n = self.normal
        return "Plane(normal=(%.6g, %.6g, %.6g), offset=%.6g, score=%.3g, support=%.3g)" % (
            n[0], n[1], n[2], self.offset, self.score, self.support)


class Result:
    """What remesh returns.

    ``vertices`` float64 (n, 3), ``faces`` int32 (m, 3), ``proxy_of_face`` int32 (m,) (the proxy,
    i.e. planar region, of each output face), ``report`` (the dict that ``symremesh run --report``
    writes), ``planes`` (the planes used, a list of Plane).
    """

    __slots__ = ("vertices", "faces", "proxy_of_face", "report", "planes")

    def __init__(self, raw):
        self.vertices = raw["vertices"]
        self.faces = raw["faces"]
        self.proxy_of_face = raw["proxy_of_face"]
        self.report = raw["report"]
        self.planes = [Plane.from_dict(p) for p in raw["planes"]]

    def __repr__(self):
        return "Result(%d vertices, %d faces, %d planes)" % (len(self.vertices), len(self.faces), len(self.planes))


def _planes_argument(planes):
    """(choice, list of dicts, planes file) for a planes= argument."""
    if planes is None:
        return "none", None, ""
    if isinstance(planes, str):
        if planes == "detect":
            return "detect", None, ""
        return "given", None, planes  # a planes file
    if isinstance(planes, os.PathLike):
        return "given", None, os.fspath(planes)
    if isinstance(planes, (Plane, dict)):
        planes = [planes]
    try:
        items = list(planes)
    except TypeError:
        raise ValueError("planes must be None, 'detect', a planes file or a list of planes, not %r" % (planes,))
    dicts = []
    for p in items:
        if isinstance(p, Plane):
            dicts.append(p.to_dict())
        elif isinstance(p, dict):
            dicts.append(p)
        else:
            try:
                values = [float(c) for c in p]
            except (TypeError, ValueError):
                values = []
            if len(values) != 4:
                raise ValueError("a plane is a Plane, a planes-file dict or (nx, ny, nz, d), not %r" % (p,))
            dicts.append({"normal": values[:3], "offset": values[3]})
    return "given", dicts, ""


def detect(vertices, faces, /, *, progress=None, **options):
    """The principal symmetry planes of a mesh, strongest first (``symremesh detect``).

    The mesh is repaired first, as the CLI does. Options: ``grid`` (N of the N^3 transform, 32 ...
    512, default 128), ``max_planes`` (1 ... 64, default 4), ``threads`` (0 = all cores),
    ``report`` / ``planes_out`` (paths to write), ``force``. ``progress(stage, fraction)`` is called
    between stages; an exception it raises stops the work and propagates.
    """
    raw = _symremesh.run(vertices, faces, "detect", None, "", options, False, "", "", progress)
    return [Plane.from_dict(p) for p in raw["planes"]]


def remesh(vertices, faces, /, planes=None, *, progress=None, **options):
    """Simplifies a mesh; returns a Result.

    ``vertices`` and ``faces`` are positional (``faces=`` is the face budget).

    ``planes``: None (plain VSA), ``"detect"`` (detect them, as ``symremesh run``), a list of Plane,
    planes-file dicts or (nx, ny, nz, d), or the path of a planes file.
    The size: one of ``proxies`` (default 50), ``faces`` (a face budget) or ``error`` (a target
    RMSD as a fraction of the bounding-box diagonal). Other options, as the CLI's: ``symmetry``
    ("auto", "off" or an amount in [0, 1]), ``iterations``, ``alpha``, ``seed``,
    ``support_distance``, ``mirror_tolerance``, ``chord_error``, ``fit_iterations``, ``grid``,
    ``max_planes``, ``threads``; files to write: ``report``, ``planes_out``, ``proxy_map``,
    ``render`` (a folder), with ``force`` to overwrite.
    """
    choice, dicts, planes_file = _planes_argument(planes)
    return Result(_symremesh.run(vertices, faces, choice, dicts, planes_file, options, True, "", "", progress))


def run(path, output, *, planes="detect", progress=None, **options):
    """``symremesh run PATH -o OUTPUT``: read, repair, detect (or the given planes), remesh, write.

    Takes remesh's options; returns its Result (the report is the one ``--report`` writes).
    """
    choice, dicts, planes_file = _planes_argument(planes)
    return Result(_symremesh.run(None, None, choice, dicts, planes_file, options, True,
                                 os.fspath(path), os.fspath(output), progress))


def load(path):
    """(vertices float64 (n, 3), faces int32 (m, 3), attributes) of an OBJ, PLY, OFF or STL file.

    Polygons are fanned into triangles. ``attributes`` holds, where a PLY file has them, "proxy"
    (int32 per face, as in a proxy map) and "face_colors" (uint8 (m, 3)).
    """
    return _symremesh.load(os.fspath(path))


def save(path, vertices, faces, /, *, force=False, face_ids=None, face_id_name="proxy", face_colors=None,
         vertex_values=None, vertex_value_name="value", vertex_colors=None):
    """Writes a mesh (.ply binary, .obj, .off) atomically; the attributes go to PLY only.

    OutputError where the folder is missing or the file exists without ``force``.
    """
    _symremesh.save(os.fspath(path), vertices, faces, force, face_ids, face_id_name, face_colors,
                    vertex_values, vertex_value_name, vertex_colors)


def evaluate(vertices, faces, result_vertices, result_faces, /, planes=(), **options):
    """``symremesh evaluate``: RMSD, Hausdorff, symmetry errors per plane and validity, as a dict.

    ``planes``: Plane, planes-file dicts or (nx, ny, nz, d). Options: ``samples`` (default 100000),
    ``seed``, ``pair_tolerance``, ``support_distance``, ``threads``.
    """
    choice, dicts, planes_file = _planes_argument(list(planes) if planes is not None else [])
    if planes_file:
        raise ValueError("evaluate takes planes, not a planes file")
    return _symremesh.evaluate(vertices, faces, result_vertices, result_faces, dicts or [], options)
