# A symmetric input remeshed from Python equals the CLI's output bit for bit, with the same options.
import json
import subprocess

import numpy as np

import symremesh

OPTIONS = {"faces": 400, "grid": 64, "seed": 3}


def without_times(report):
    """The report less what differs between two runs of the same work: times and paths."""
    r = json.loads(json.dumps(report))
    r.pop("timings", None)
    r.pop("input", None)
    r["output"].pop("path", None)
    for section in ("remesh",):
        r[section].pop("timings", None)
    r.pop("detect_timings", None)
    r.pop("attributes", None)  # what the file's colours became: arrays have none
    return r


def test_remesh_from_python_equals_the_cli(tmp_path, cli, mask):
    cli_out, cli_report = tmp_path / "cli.ply", tmp_path / "cli.json"
    # The demo mask is coloured; arrays carry no colours, so the CLI drops them too.
    subprocess.run([cli, "run", str(mask), "-o", str(cli_out), "--report", str(cli_report), "--quiet",
                    "--faces", "400", "--grid", "64", "--seed", "3", "--no-attributes"], check=True)
    v, f, _ = symremesh.load(mask)
    r = symremesh.remesh(v, f, "detect", **OPTIONS)
    py_out = tmp_path / "py.ply"
    symremesh.save(py_out, r.vertices, r.faces)
    assert py_out.read_bytes() == cli_out.read_bytes()
    v2, f2, _ = symremesh.load(cli_out)
    np.testing.assert_array_equal(r.vertices, v2)
    np.testing.assert_array_equal(r.faces, f2)
    assert without_times(r.report) == without_times(json.loads(cli_report.read_text()))
    assert r.report["remesh"]["symmetry"]["amount"] == 1.0  # symmetric: the case that matters


def test_run_from_python_equals_the_cli(tmp_path, cli, mask):
    cli_out = tmp_path / "cli.off"
    subprocess.run([cli, "run", str(mask), "-o", str(cli_out), "--quiet", "--proxies", "40", "--grid", "64",
                    "--symmetry", "0.5"], check=True)
    py_out = tmp_path / "py.off"
    r = symremesh.run(mask, py_out, proxies=40, grid=64, symmetry=0.5)
    assert py_out.read_bytes() == cli_out.read_bytes()
    assert r.report["input"] == str(mask) and r.report["output"]["path"] == str(py_out)
