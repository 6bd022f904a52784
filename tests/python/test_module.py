# The Python module on numpy arrays: round trips, results, every exception, the GIL and progress.
import json
import threading

import numpy as np
import pytest

import symremesh
from conftest import uv_sphere


def test_public_names():
    for name in symremesh.__all__:
        assert hasattr(symremesh, name), name
    assert issubclass(symremesh.InputError, ValueError)
    assert issubclass(symremesh.InputError, symremesh.Error)
    assert issubclass(symremesh.OutputError, OSError)
    assert symremesh.remesh.__doc__ and symremesh.detect.__doc__


@pytest.mark.parametrize("suffix", [".ply", ".obj", ".off"])
def test_save_load_round_trip(tmp_path, sphere, suffix):
    v, f = sphere
    path = tmp_path / ("sphere" + suffix)
    symremesh.save(path, v, f)
    v2, f2, attributes = symremesh.load(path)
    assert v2.dtype == np.float64 and v2.shape == v.shape
    assert f2.dtype == np.int32 and f2.shape == f.shape
    np.testing.assert_array_equal(v2, v)  # shortest round-trip text and binary doubles: exact
    np.testing.assert_array_equal(f2, f)
    assert attributes == {}


def test_save_load_attributes(tmp_path, sphere):
    v, f = sphere
    ids = np.arange(len(f), dtype=np.int32) % 7
    colors = np.tile(np.array([[10, 20, 30]], dtype=np.uint8), (len(f), 1))
    path = tmp_path / "ids.ply"
    symremesh.save(path, v, f, face_ids=ids, face_colors=colors)
    _, _, attributes = symremesh.load(path)
    np.testing.assert_array_equal(attributes["proxy"], ids)
    np.testing.assert_array_equal(attributes["face_colors"], colors)


def test_detect_finds_the_mirror_plane(sphere):
    planes = symremesh.detect(*sphere, grid=64, max_planes=2)
    assert 1 <= len(planes) <= 2
    first = planes[0]
    assert isinstance(first, symremesh.Plane)
    assert abs(abs(first.normal[0]) - 1.0) < 1e-3 or abs(abs(first.normal[2]) - 1.0) < 1e-3
    assert abs(first.offset) < 1e-3
    assert 0.0 <= first.score <= 1.0 and 0.0 <= first.support <= 1.0


def test_plane_dict_round_trip():
    p = symremesh.Plane((2.0, 0.0, 0.0), 0.5, score=0.9, support=0.8)
    assert p.normal == (1.0, 0.0, 0.0)  # normalised, as the planes file reads it
    d = p.to_dict()
    assert set(d) == {"normal", "offset", "score", "strength", "support", "residual"}
    assert symremesh.Plane.from_dict(d) == p
    json.dumps(d)  # a planes-file entry
    with pytest.raises(ValueError):
        symremesh.Plane((0.0, 0.0, 0.0), 0.0)
    with pytest.raises(ValueError):
        symremesh.Plane.from_dict({"offset": 0.0})


def test_remesh_arrays_and_report(sphere):
    v, f = sphere
    r = symremesh.remesh(v, f, [(1.0, 0.0, 0.0, 0.0)], faces=200)
    assert r.vertices.dtype == np.float64 and r.vertices.ndim == 2 and r.vertices.shape[1] == 3
    assert r.faces.dtype == np.int32 and r.faces.shape[1] == 3
    assert r.vertices.flags.c_contiguous and r.faces.flags.c_contiguous
    assert not r.vertices.flags.owndata and not r.faces.flags.owndata  # views of the C++ result
    assert abs(len(r.faces) - 200) <= 0.02 * 200 + 2
    assert r.faces.min() >= 0 and r.faces.max() < len(r.vertices)
    assert r.proxy_of_face.shape == (len(r.faces),) and r.proxy_of_face.dtype == np.int32
    assert r.report["plane_source"] == "given"
    assert r.report["output"]["faces"] == len(r.faces)
    assert r.report["target"]["kind"] == "faces"
    assert r.planes[0].normal == (1.0, 0.0, 0.0)
    json.dumps(r.report)
    # Mirror symmetric in x = 0: every vertex has its mirror image among the vertices.
    mirrored = r.vertices * np.array([-1.0, 1.0, 1.0])
    d = np.min(np.linalg.norm(mirrored[:, None, :] - r.vertices[None, :, :], axis=2), axis=1)
    assert np.max(d) < 1e-9


def test_remesh_plane_forms_agree(sphere):
    v, f = sphere
    forms = [[symremesh.Plane((1.0, 0.0, 0.0), 0.0)], [{"normal": [1.0, 0.0, 0.0], "offset": 0.0}],
             [(1.0, 0.0, 0.0, 0.0)], np.array([[1.0, 0.0, 0.0, 0.0]])]
    results = [symremesh.remesh(v, f, p, proxies=20) for p in forms]
    for r in results[1:]:
        np.testing.assert_array_equal(r.vertices, results[0].vertices)
        np.testing.assert_array_equal(r.faces, results[0].faces)


def test_remesh_accepts_open3d_and_trimesh_dtypes(sphere):
    v, f = sphere
    a = symremesh.remesh(v, f.astype(np.int32), proxies=20)   # Open3D: float64, int32
    b = symremesh.remesh(v, f.astype(np.int64), proxies=20)   # trimesh: float64, int64
    c = symremesh.remesh(v.tolist(), f.tolist(), proxies=20)  # plain lists
    d = symremesh.remesh(np.asfortranarray(v), f[:, :], proxies=20)  # not C-contiguous
    for r in (b, c, d):
        np.testing.assert_array_equal(r.vertices, a.vertices)
        np.testing.assert_array_equal(r.faces, a.faces)
    assert a.report["plane_source"] == "none"


def test_remesh_detect_and_write_files(tmp_path, sphere):
    report = tmp_path / "report.json"
    r = symremesh.remesh(*sphere, "detect", proxies=30, grid=64, report=str(report), planes_out=str(tmp_path / "p.json"))
    assert r.report["plane_source"] == "detect"
    written = json.loads(report.read_text())
    assert written["planes"] == r.report["planes"]
    assert written["remesh"] == r.report["remesh"]
    with pytest.raises(symremesh.OutputError):  # exists, no force
        symremesh.remesh(*sphere, proxies=30, report=str(report))
    symremesh.remesh(*sphere, proxies=30, report=str(report), force=True)


def test_evaluate(sphere):
    v, f = sphere
    same = symremesh.evaluate(v, f, v, f, [(1.0, 0.0, 0.0, 0.0)], samples=2000)
    assert same["rmsd"] < 1e-12
    r = symremesh.remesh(v, f, proxies=20)
    e = symremesh.evaluate(v, f, r.vertices, r.faces, samples=2000)
    assert 0.0 < e["rmsd"] < 0.1


BAD_ARRAYS = [
    ("vertices", lambda v, f: (v[:, :2], f), "shape"),
    ("vertices", lambda v, f: (v.astype(np.int64), f), "float"),
    ("vertices", lambda v, f: (v[:0], f), "non-empty"),
    ("vertices", lambda v, f: (np.where(np.arange(len(v))[:, None] == 3, np.nan, v), f), "NaN"),
    ("vertices", lambda v, f: (np.where(np.arange(len(v))[:, None] == 3, np.inf, v), f), "infinite"),
    ("vertices", lambda v, f: (None, f), "None"),
    ("vertices", lambda v, f: ("abc", f), "shape"),
    ("vertices", lambda v, f: (v[None], f), "shape"),
    ("faces", lambda v, f: (v, f.astype(np.float64)), "integer"),
    ("faces", lambda v, f: (v, f[:, :2]), "shape"),
    ("faces", lambda v, f: (v, f[:0]), "non-empty"),
    ("faces", lambda v, f: (v, f + len(v)), "outside"),
    ("faces", lambda v, f: (v, f - 10**6), "outside"),
    ("faces", lambda v, f: (v, f.astype(bool)), "integer"),
    ("faces", lambda v, f: (v, np.array([[0, 1, 2**40]])), "outside"),
]


@pytest.mark.parametrize("which,make,words", BAD_ARRAYS)
def test_bad_arrays_raise_value_error(sphere, which, make, words):
    v, f = make(*sphere)
    for call in (lambda: symremesh.remesh(v, f), lambda: symremesh.detect(v, f),
                 lambda: symremesh.evaluate(v, f, *sphere), lambda: symremesh.save("unused.ply", v, f)):
        with pytest.raises(ValueError) as e:
            call()
        assert which in str(e.value) and words in str(e.value)


def test_unusable_mesh_is_input_error():
    v = np.zeros((3, 3))
    f = np.array([[0, 1, 2]])
    with pytest.raises(symremesh.InputError):  # one degenerate face: nothing left after the repair
        symremesh.remesh(v, f)


@pytest.mark.parametrize("options,words", [
    ({"no_such_option": 1}, "unknown option"),
    ({"proxies": 10, "faces": 100}, "exclude"),
    ({"faces": 2}, "faces"),
    ({"faces": "100"}, "integer"),
    ({"faces": 10.5}, "integer"),
    ({"proxies": 0}, "proxy"),
    ({"iterations": -1}, "iteration"),
    ({"alpha": 2.0}, "alpha"),
    ({"error": 0.0}, "error"),
    ({"symmetry": "sometimes"}, "symmetry"),
    ({"symmetry": 1.5}, "symmetry"),
    ({"grid": 8}, "grid"),
    ({"threads": -1}, "threads"),
    ({"seed": -1}, "range"),
    ({"seed": 2**70}, "range"),
    ({"force": "yes"}, "force"),
    ({"report": 3}, "report"),
])
def test_bad_options_raise_value_error(sphere, options, words):
    with pytest.raises(ValueError) as e:
        symremesh.remesh(*sphere, **options)
    assert words in str(e.value)
    assert not isinstance(e.value, symremesh.InputError)


def test_bad_planes_raise_value_error(sphere):
    for planes in ([(0.0, 0.0, 0.0, 1.0)], [(1.0, 0.0)], [{"normal": [1, 0, 0]}], 5, [(float("nan"), 0, 1, 0)]):
        with pytest.raises(ValueError):
            symremesh.remesh(*sphere, planes)
    with pytest.raises(ValueError):
        symremesh.detect(*sphere, proxies=3)  # not an option of detect


def test_file_errors(tmp_path, sphere):
    with pytest.raises(symremesh.InputError) as e:
        symremesh.load(tmp_path / "missing.ply")
    assert "missing.ply" in str(e.value)
    (tmp_path / "junk.obj").write_text("v 1 2\nf 1 2 3\n")
    with pytest.raises(symremesh.InputError):
        symremesh.load(tmp_path / "junk.obj")
    with pytest.raises(symremesh.InputError):
        symremesh.run(tmp_path / "missing.ply", tmp_path / "out.ply")
    with pytest.raises(symremesh.InputError):
        symremesh.remesh(*sphere, str(tmp_path / "missing-planes.json"))
    with pytest.raises(symremesh.OutputError):
        symremesh.save(tmp_path / "no" / "folder.ply", *sphere)
    symremesh.save(tmp_path / "here.ply", *sphere)
    with pytest.raises(symremesh.OutputError):
        symremesh.save(tmp_path / "here.ply", *sphere)
    symremesh.save(tmp_path / "here.ply", *sphere, force=True)
    with pytest.raises(ValueError):
        symremesh.save(tmp_path / "x.stl", *sphere)  # STL is read, not written
    with pytest.raises(ValueError):
        symremesh.save(tmp_path / "ids.ply", *sphere, face_ids=np.arange(3))


def test_progress_callback(sphere):
    seen = []
    symremesh.remesh(*sphere, "detect", proxies=20, grid=64, progress=lambda s, x: seen.append((s, x)))
    assert seen, "no progress reported"
    assert all(isinstance(s, str) and 0.0 <= x <= 1.0 for s, x in seen)
    stages = {s.split()[0] for s, _ in seen}
    assert "repair" in stages


def test_progress_exception_stops_the_run(sphere):
    class Stop(Exception):
        pass

    def stop(stage, fraction):
        raise Stop(stage)

    with pytest.raises(Stop):
        symremesh.remesh(*sphere, proxies=20, progress=stop)
    # The interpreter and the module work on.
    assert len(symremesh.remesh(*sphere, proxies=20).faces) > 0


def test_gil_is_released(sphere):
    big = uv_sphere(rings=96, segments=128)
    done = threading.Event()
    ticks = 0

    def work():
        symremesh.remesh(*big, proxies=100)
        done.set()

    t = threading.Thread(target=work)
    t.start()
    while not done.is_set():
        ticks += 1
        done.wait(0.001)
    t.join()
    assert ticks > 20  # the main thread ran while the remesh did


def test_float32_vertices_are_read_as_float64(sphere):
    v, f = sphere
    a = symremesh.remesh(v.astype(np.float32), f, proxies=20)
    b = symremesh.remesh(v.astype(np.float32).astype(np.float64), f, proxies=20)
    np.testing.assert_array_equal(a.vertices, b.vertices)


CTRL_C = """
import os, signal, sys, threading, time
import symremesh
from conftest import uv_sphere
v, f = uv_sphere(rings=120, segments=160)
threading.Timer(0.2, lambda: os.kill(os.getpid(), signal.SIGINT)).start()
try:
    symremesh.remesh(v, f, "detect", faces=2000)
    print("not interrupted")
except KeyboardInterrupt:
    print("interrupted")
print(len(symremesh.remesh(*uv_sphere(), proxies=10).faces) > 0)
"""


def test_ctrl_c_stops_a_run():
    import os
    import subprocess
    import sys
    r = subprocess.run([sys.executable, "-c", CTRL_C], capture_output=True, text=True, timeout=120,
                       cwd=os.path.dirname(os.path.abspath(__file__)))
    assert r.stdout.split() == ["interrupted", "True"], r.stdout + r.stderr


def test_far_off_scales_do_not_crash(sphere):
    v, f = sphere
    for scale in (1e37, 1e-37):  # within the readers' range; detect's kd-tree holds floats
        r = symremesh.remesh(v * scale, f, "detect", grid=32, faces=100)
        assert np.all(np.isfinite(r.vertices)) and len(r.faces) > 0


def test_numpy_scalars_as_options(sphere):
    a = symremesh.remesh(*sphere, proxies=np.int64(20), alpha=np.float32(0.5), symmetry=np.float64(0.0),
                         force=np.True_, seed=np.uint64(5))
    b = symremesh.remesh(*sphere, proxies=20, alpha=float(np.float32(0.5)), symmetry=0.0, force=True, seed=5)
    np.testing.assert_array_equal(a.vertices, b.vertices)
