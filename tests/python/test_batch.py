# symremesh.batch on a LocalCluster of 2 worker processes on loopback (docs/cluster.md): 20 small
# procedural meshes; outputs valid and equal to the CLI's batch mode bit for bit, a worker killed
# mid-file, a bad file, resuming, refusing to overwrite, the command line.
import json
import os
import signal
import subprocess
import sys
import threading
import time

import pytest

import symremesh
from symremesh.batch import remesh_collection  # imports distributed only when called

from conftest import uv_sphere

# The shapes' mirror plane given, not detected: a third of each file's time saved.
OPTIONS = {"faces": 100, "planes": [(1.0, 0.0, 0.0, 0.0)]}
CLI_OPTIONS = ["--faces", "100", "--plane", "1,0,0,0"]
FILES = 20


@pytest.fixture(autouse=True)
def distributed():
    # Per test, not at import: run_pytest.py reports a suite whose tests all skipped as skipped.
    return pytest.importorskip("distributed", reason="symremesh.batch needs python3-distributed "
                                                     "(scripts/bootstrap installs it)")


def without_times(report):
    """A report less what differs between two runs of the same work: times, paths, the batch's hash."""
    r = json.loads(json.dumps(report))
    for key in ("timings", "input", "detect_timings", "batch"):
        r.pop(key, None)
    r["output"].pop("path", None)
    r["remesh"].pop("timings", None)
    return r


def outputs_of(folder):
    return sorted(os.listdir(folder))


@pytest.fixture(scope="module")
def inputs(tmp_path_factory):
    """20 ellipsoids with bumps, 200 to 450 faces each, as PLY, OBJ and OFF."""
    folder = tmp_path_factory.mktemp("in")
    for i in range(FILES):
        v, f = uv_sphere(rings=9 + i % 4, segments=14 + 2 * (i % 3), radii=(1.0, 0.6 + 0.02 * i, 0.5),
                         bump=0.1 + 0.02 * i)
        symremesh.save(folder / ("m%02d.%s" % (i, ("ply", "obj", "off")[i % 3])), v, f)
    return folder


@pytest.fixture(scope="module")
def cli_batch(tmp_path_factory, inputs, cli):
    """`symremesh run FOLDER -o cli/{name}.ply --jobs 2` on the same files and options."""
    out = tmp_path_factory.mktemp("cli")
    subprocess.run([cli, "run", str(inputs), "-o", str(out / "{name}.ply"), "--jobs", "2", "--quiet",
                    "--planes-out", str(out / "{name}.planes.json"), *CLI_OPTIONS], check=True)
    return out


@pytest.fixture(scope="module")
def cluster():
    dask = pytest.importorskip("dask")
    pytest.importorskip("distributed", reason="symremesh.batch needs python3-distributed (scripts/bootstrap installs it)")
    from distributed import Client, LocalCluster

    with dask.config.set({"distributed.scheduler.allowed-failures": 3}):
        c = LocalCluster(n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1",
                         dashboard_address=None)
        client = Client(c)
        yield c, client
        client.close()
        c.close()


@pytest.fixture(scope="module")
def first_batch(tmp_path_factory, inputs, cluster):
    out = tmp_path_factory.mktemp("dask")
    seen = []
    summary = remesh_collection([inputs], str(out / "{name}.ply"), client=cluster[1], progress=seen.append,
                                planes_out=str(out / "{name}.planes.json"), **OPTIONS)
    return out, summary, seen


def assert_same_as_cli(out, cli_out, names):
    for name in names:
        assert (out / (name + ".ply")).read_bytes() == (cli_out / (name + ".ply")).read_bytes(), name
        ours, theirs = (json.loads((o / (name + ".planes.json")).read_text()) for o in (out, cli_out))
        ours.pop("timings")
        theirs.pop("timings")
        assert ours == theirs, name
        ours = json.loads((out / (name + ".report.json")).read_text())
        theirs = json.loads((cli_out / (name + ".report.json")).read_text())
        assert without_times(ours) == without_times(theirs), name


def test_every_output_is_valid_and_equals_the_cli_batch(first_batch, cli_batch):
    out, summary, seen = first_batch
    names = ["m%02d" % i for i in range(FILES)]
    assert outputs_of(out) == sorted([n + e for n in names for e in (".ply", ".planes.json", ".report.json")]
                                     + ["summary.json"])
    assert len(seen) == FILES and summary["failed"] == 0 and summary["totals"]["succeeded"] == FILES
    for e in summary["files"]:
        assert e["exit_code"] == 0 and not e["skipped"] and e["result"]["valid"], e
        assert 50 < e["result"]["output_faces"] <= 100  # the budget, or what the topology allows
        v, f, _ = symremesh.load(e["output"])
        assert len(f) == e["result"]["output_faces"] and len(v) > 0
    assert json.loads((out / "summary.json").read_text()) == json.loads(json.dumps(summary))
    assert summary["totals"]["output_faces"] == sum(e["result"]["output_faces"] for e in summary["files"])
    assert_same_as_cli(out, cli_batch, names)
    # The CLI's summary lists the same figures per file.
    cli_files = json.loads((cli_batch / "summary.json").read_text())["files"]
    assert [e["result"] for e in cli_files] == [e["result"] for e in summary["files"]]


def test_a_rerun_does_nothing(first_batch, inputs, cluster):
    out, _, _ = first_batch
    before = {n: os.stat(out / n).st_mtime_ns for n in outputs_of(out) if n != "summary.json"}
    summary = remesh_collection([inputs], str(out / "{name}.ply"), client=cluster[1],
                                planes_out=str(out / "{name}.planes.json"), **OPTIONS)
    assert summary["totals"]["skipped"] == FILES and summary["failed"] == 0
    assert {n: os.stat(out / n).st_mtime_ns for n in outputs_of(out) if n != "summary.json"} == before
    # Other settings are not a resume: the outputs are refused, as the CLI refuses them.
    with pytest.raises(symremesh.OutputError, match="exists"):
        remesh_collection([inputs], str(out / "{name}.ply"), client=cluster[1], faces=120)
    assert {n: os.stat(out / n).st_mtime_ns for n in outputs_of(out) if n != "summary.json"} == before


def test_a_resumed_batch_redoes_only_what_is_missing(first_batch, inputs, cluster, tmp_path):
    out, _, _ = first_batch
    for name in ("m03", "m11"):
        for suffix in (".ply", ".planes.json", ".report.json"):
            (tmp_path / (name + suffix)).write_bytes((out / (name + suffix)).read_bytes())
    files = [inputs / n for n in ("m03.ply", "m07.obj", "m11.off")]
    (tmp_path / "m07.report.json").write_bytes((out / "m07.report.json").read_bytes())  # no mesh: redone
    summary = remesh_collection(files, str(tmp_path / "{name}.ply"), client=cluster[1],
                                planes_out=str(tmp_path / "{name}.planes.json"), **OPTIONS)
    assert [e["skipped"] for e in summary["files"]] == [True, False, True]
    assert (tmp_path / "m07.ply").read_bytes() == (out / "m07.ply").read_bytes()


def test_a_worker_killed_mid_file_costs_only_that_attempt(cluster, inputs, cli_batch, tmp_path):
    c, client = cluster
    pids = client.run(os.getpid)
    result, killed = {}, []
    # What a worker killed while it renamed its files into place would leave: a temporary name.
    (tmp_path / ".m05.ply.batch-0123456789abcdef.ply").write_bytes(b"ply\n")

    def batch():
        result["summary"] = remesh_collection([inputs], str(tmp_path / "{name}.ply"), client=client,
                                              planes_out=str(tmp_path / "{name}.planes.json"), **OPTIONS)

    thread = threading.Thread(target=batch)
    thread.start()
    deadline = time.monotonic() + 60
    while not killed and time.monotonic() < deadline and thread.is_alive():
        for address, keys in client.processing().items():
            # A worker that has finished a file and works on the next: mid-file, outputs on disk.
            if keys and address in pids and len(os.listdir(tmp_path)) >= 4:
                os.kill(pids[address], signal.SIGKILL)
                killed.append((address, keys))
                break
        time.sleep(0.05)
    thread.join(120)
    assert killed, "no worker was seen working"
    assert not thread.is_alive(), "the batch hangs after a worker died"
    summary = result["summary"]
    assert summary["failed"] == 0 and summary["totals"]["succeeded"] == FILES
    names = ["m%02d" % i for i in range(FILES)]
    # Nothing partial: exactly the outputs, no temporary file.
    assert outputs_of(tmp_path) == sorted([n + e for n in names for e in (".ply", ".planes.json", ".report.json")]
                                          + ["summary.json"])
    assert_same_as_cli(tmp_path, cli_batch, names)
    client.wait_for_workers(2, timeout=60)  # the nanny restarted it


def test_a_bad_file_is_recorded_and_the_rest_done(inputs, cluster, tmp_path):
    folder = tmp_path / "in"
    folder.mkdir()
    for n in ("m00.ply", "m01.obj"):
        (folder / n).write_bytes((inputs / n).read_bytes())
    (folder / "broken.obj").write_text("v 0 0 0\nv 1 0 0\nf 1 2 7\n")
    out = tmp_path / "out"
    out.mkdir()
    summary = remesh_collection([folder], str(out / "{name}.ply"), client=cluster[1], **OPTIONS)
    by_name = {os.path.basename(e["input"]): e for e in summary["files"]}
    assert by_name["broken.obj"]["exit_code"] == 3 and "broken.obj" in by_name["broken.obj"]["error"]
    assert "\n" not in by_name["broken.obj"]["error"]
    assert by_name["m00.ply"]["exit_code"] == 0 and by_name["m01.obj"]["exit_code"] == 0
    assert summary["failed"] == 1 and summary["succeeded"] == 2
    assert outputs_of(out) == ["m00.ply", "m00.report.json", "m01.ply", "m01.report.json", "summary.json"]


def test_bad_calls_fail_before_any_work(inputs, cluster, tmp_path):
    client = cluster[1]
    with pytest.raises(ValueError, match=r"needs \{name\}"):
        remesh_collection([inputs], str(tmp_path / "out.ply"), client=client, **OPTIONS)
    with pytest.raises(symremesh.InputError, match="no such file"):
        remesh_collection([tmp_path / "missing.ply"], str(tmp_path / "{name}.ply"), client=client)
    with pytest.raises(ValueError, match="unknown option 'facez'"):
        remesh_collection([inputs], str(tmp_path / "{name}.ply"), client=client, facez=3)
    with pytest.raises(ValueError, match="at least 4"):  # the library's own check, from a worker
        remesh_collection([inputs / "m00.ply"], str(tmp_path / "{name}.ply"), client=client, faces=2)
    with pytest.raises(symremesh.OutputError, match="does not exist"):
        remesh_collection([inputs], str(tmp_path / "nowhere" / "{name}.ply"), client=client, **OPTIONS)
    assert outputs_of(tmp_path) == []


def test_the_command_line(inputs, cluster, tmp_path):
    c, _ = cluster
    env = dict(os.environ)
    files = [str(inputs / n) for n in ("m00.ply", "m01.obj")]
    command = [sys.executable, "-m", "symremesh.batch", *files, "-o", str(tmp_path / "{name}.off"),
               "--scheduler", c.scheduler_address, *CLI_OPTIONS]
    done = subprocess.run(command, env=env, capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    assert "2 of 2 files done" in done.stderr
    assert outputs_of(tmp_path) == ["m00.off", "m00.report.json", "m01.off", "m01.report.json", "summary.json"]
    again = subprocess.run(command + ["--quiet"], env=env, capture_output=True, text=True, timeout=120)
    assert again.returncode == 0 and again.stderr == ""
    assert json.loads((tmp_path / "summary.json").read_text())["totals"]["skipped"] == 2
    usage = subprocess.run([sys.executable, "-m", "symremesh.batch", *files, "-o", str(tmp_path / "x.ply"),
                            "--scheduler", c.scheduler_address], env=env, capture_output=True, text=True,
                           timeout=120)
    assert usage.returncode == 2
    assert usage.stderr.strip().count("\n") == 0 and "needs {name}" in usage.stderr


def test_no_worker_left_ends_the_batch(inputs, tmp_path):
    from distributed import Client, LocalCluster

    with LocalCluster(n_workers=0, processes=True, host="127.0.0.1", dashboard_address=None) as empty, \
            Client(empty) as client:
        start = time.monotonic()
        summary = remesh_collection([inputs / "m00.ply", inputs / "m01.obj"], str(tmp_path / "{name}.ply"),
                                    client=client, no_worker_timeout=1.0, **OPTIONS)
    assert time.monotonic() - start < 30
    assert summary["failed"] == 2 and all("no worker" in e["error"] for e in summary["files"])
    assert outputs_of(tmp_path) == ["summary.json"]
