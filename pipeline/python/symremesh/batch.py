"""symremesh.batch: ``symremesh run``'s batch mode on a Dask cluster, one task per file (docs/cluster.md).

``remesh_collection(paths, "low/{name}.ply", client=client, faces=1000)`` names, checks and
summarises files as ``symremesh run FOLDER -o low/{name}.ply`` does and writes the same outputs,
bit for bit; each file is a task that calls the module in a worker. Inputs and outputs live on a
filesystem every worker shares, under the same paths.

- Atomic: a task writes its files under hidden temporary names in the output folders, then the
  report (with the hash of the settings), then renames the outputs into place. A worker that dies
  leaves only temporary names, which the client removes.
- Fault tolerant: a task whose worker dies (killed, out of memory) runs again on another worker, at
  most ``distributed.scheduler.allowed-failures`` more times; a file that fails (bad input, a
  failed run) is recorded and not retried; with no worker left for ``no_worker_timeout`` seconds
  the remaining files are recorded as failed.
- Resumable: a file whose report carries the same settings hash (options, planes, version, the
  input's path, size and modification time) and whose outputs all exist is skipped.
- The client holds only paths and summaries: the meshes stay in the workers.

Needs the ``distributed`` package (Debian: python3-distributed); the rest of symremesh does not.
"""

from __future__ import annotations

import hashlib
import json
import math
import os
import threading
import time
import uuid
from typing import Any, Callable, Dict, List, Optional, Sequence

import symremesh
from . import _symremesh

__all__ = ["remesh_collection", "RUN_OPTIONS", "main"]

# The module's run() options a batch passes through (docs/python.md); the path options are
# templates handled here.
RUN_OPTIONS = ("proxies", "faces", "error", "symmetry", "iterations", "alpha", "seed", "support_distance",
               "mirror_tolerance", "chord_error", "fit_iterations", "grid", "max_planes", "attributes", "threads")
PATH_TEMPLATES = ("report", "planes_out", "proxy_map")
# Exit codes of the CLI (docs/user-guide.md): a file's exit_code in the summary is one of these.
EXIT_FAILED, EXIT_USAGE, EXIT_INPUT, EXIT_OUTPUT = 1, 2, 3, 4
STAGING = ".batch-"  # marks the temporary names: .<final name>.batch-<token><ext>


# --- In the worker ---

def _finite(value):
    """The value with non-finite floats as None: the report file holds JSON, as the CLI writes it."""
    if isinstance(value, float):
        return value if math.isfinite(value) else None
    if isinstance(value, dict):
        return {k: _finite(v) for k, v in value.items()}
    if isinstance(value, list):
        return [_finite(v) for v in value]
    return value


def _staging_path(final: str, token: str) -> str:
    folder, base = os.path.split(final)
    return os.path.join(folder, "." + base + STAGING + token + os.path.splitext(base)[1])


def _write_text_atomically(path: str, text: str, token: str) -> None:
    tmp = _staging_path(path, token)
    try:
        with open(tmp, "w", encoding="utf-8") as f:
            f.write(text)
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.remove(tmp)
        raise


def _worker_threads(threads: int) -> int:
    """The library threads of one task: given, or the worker's cores shared among its task threads."""
    if threads:
        return threads
    try:
        from distributed import get_worker
        worker = get_worker()
        task_threads = getattr(worker, "state", worker).nthreads
    except (ImportError, ValueError):
        task_threads = 1
    return max(1, len(os.sched_getaffinity(0)) // max(1, task_threads))


def _entry(job: Dict[str, Any], code: int, seconds: float, error: str = "", result=None) -> Dict[str, Any]:
    e = {"input": job["input"], "output": job["output"], "exit_code": code, "seconds": seconds, "skipped": False}
    if code:
        e["error"] = error
    else:
        e["result"] = result
    return e


def remesh_file(job: Dict[str, Any], planes, options: Dict[str, Any]) -> Dict[str, Any]:
    """One file of a batch, run in a worker: the summary entry of ``job`` (never raises for the file's
    own failure, so that a failure is recorded and not retried)."""
    start = time.monotonic()
    token = uuid.uuid4().hex[:16]
    finals = {k: job[k] for k in ("output", "planes_out", "proxy_map") if job.get(k)}
    staged = {k: _staging_path(p, token) for k, p in finals.items()}
    try:
        opts = dict(options)
        opts["threads"] = _worker_threads(opts.get("threads") or 0)
        for k in ("planes_out", "proxy_map"):
            if k in staged:
                opts[k] = staged[k]
        result = symremesh.run(job["input"], staged["output"], planes=planes, **opts)
        report = result.report
        del result  # the mesh: not needed past this point
        report["output"]["path"] = job["output"]
        seconds = time.monotonic() - start
        report["batch"] = {"settings_hash": job["settings_hash"], "seconds": seconds}
        # The report first: it marks the outputs as this batch's, so a run stopped between the
        # renames is redone by a resumed batch instead of refused as someone else's files.
        _write_text_atomically(job["report"], json.dumps(_finite(report), indent=2, ensure_ascii=False) + "\n", token)
        for k, final in finals.items():
            os.replace(staged[k], final)
        return _entry(job, 0, seconds, result=_symremesh.item_summary(report))
    except symremesh.InputError as e:
        code, message = EXIT_INPUT, str(e)
    except symremesh.OutputError as e:
        code, message = EXIT_OUTPUT, str(e)
    except ValueError as e:
        code, message = EXIT_USAGE, str(e)
    except symremesh.Error as e:
        code, message = EXIT_FAILED, str(e)
    except (OSError, MemoryError, RuntimeError) as e:
        code, message = EXIT_FAILED, "%s: internal error: %s" % (job["input"], e)
    finally:
        for p in staged.values():
            if os.path.exists(p):
                os.remove(p)
    return _entry(job, code, time.monotonic() - start, error=message)


# --- On the client ---

def _planes_setting(planes):
    """(planes for run(), their canonical form for the settings hash). A planes file is read here,
    once, so that a bad one stops the batch before any work (InputError, exit 3)."""
    if planes is None or (isinstance(planes, str) and planes == "detect"):
        return planes, planes
    if isinstance(planes, (str, os.PathLike)):
        path = os.fspath(planes)
        try:
            with open(path, encoding="utf-8") as f:
                document = json.load(f)
            items = document["planes"]
        except (OSError, ValueError, KeyError, TypeError) as e:
            raise symremesh.InputError("%s: not a readable planes file (%s)" % (path, e))
        try:
            canonical = _symremesh.check_planes(items)
        except ValueError as e:
            raise symremesh.InputError("%s: %s" % (path, e))
        return canonical, canonical
    _, dicts, _ = symremesh._planes_argument(planes)
    canonical = _symremesh.check_planes(dicts)
    return canonical, canonical


def _digest(value) -> str:
    return hashlib.sha256(json.dumps(value, sort_keys=True).encode()).hexdigest()


def _read_json(path: str):
    try:
        with open(path, encoding="utf-8") as f:
            return json.load(f)
    except (OSError, ValueError):
        return None


def _plan(paths, output_template, templates, options_hash, force):
    """The jobs and the entries of the files to skip, in input order; raises for a usage error
    (ValueError), a missing input (InputError) or an output in the way (OutputError), before any
    work, as the CLI's batch mode does."""
    files = _symremesh.expand_inputs([os.fspath(p) for p in paths])
    named = {"-o": output_template, **{k: v for k, v in templates.items() if v}}
    for t in named.values():
        if len(files) > 1 and "{name}" not in t:
            raise ValueError("%s: with several inputs an output name needs {name}" % t)
    jobs, entries, seen = [], [None] * len(files), set()
    for i, f in enumerate(files):
        output = _symremesh.expand_template(output_template, f)
        stem = os.path.splitext(os.path.basename(f))[0]
        job = {"index": i, "input": f, "output": output,
               "report": (_symremesh.expand_template(templates["report"], f) if templates.get("report")
                          else os.path.join(os.path.dirname(output), stem + ".report.json"))}
        for k in ("planes_out", "proxy_map"):
            if templates.get(k):
                job[k] = _symremesh.expand_template(templates[k], f)
        outputs = [job[k] for k in ("output", "planes_out", "proxy_map", "report") if job.get(k)]
        source = os.path.realpath(f)
        for p in outputs:
            canon = os.path.realpath(p)
            if canon == source:
                raise symremesh.OutputError(p + ": refusing to overwrite the input file")
            if canon in seen:
                raise ValueError(p + ": two inputs map to the same output (inputs with the same name?)")
            seen.add(canon)
        st = os.stat(f)
        job["settings_hash"] = _digest({"options": options_hash, "input": source, "bytes": st.st_size,
                                        "mtime_ns": st.st_mtime_ns})
        report = _read_json(job["report"]) if os.path.exists(job["report"]) else None
        ours = (isinstance(report, dict) and isinstance(report.get("batch"), dict)
                and report["batch"].get("settings_hash") == job["settings_hash"])
        if ours and all(os.path.exists(p) for p in outputs):
            entries[i] = {"input": f, "output": output, "exit_code": 0,
                          "seconds": report["batch"].get("seconds", 0.0), "skipped": True,
                          "result": _symremesh.item_summary(report)}
            continue
        if not ours:
            for p in outputs:
                _symremesh.check_output_path(p, force)
        else:
            for p in outputs:  # this batch's own files: only the folders need checking
                _symremesh.check_output_path(p, True)
        jobs.append(job)
    return files, jobs, entries


def _remove_staged(folders_and_names) -> int:
    """Removes the temporary files a task left behind (a worker killed while writing). Returns how many."""
    removed = 0
    for folder, names in folders_and_names.items():
        try:
            listing = list(os.scandir(folder or "."))
        except OSError:
            continue
        for e in listing:
            if e.name.startswith(".") and STAGING in e.name and e.name.lstrip(".").split(STAGING)[0] in names:
                try:
                    os.remove(e.path)
                    removed += 1
                except FileNotFoundError:
                    pass
    return removed


def _output_names(files, output_template, templates):
    folders: Dict[str, set] = {}
    for f in files:
        outputs = [_symremesh.expand_template(output_template, f)]
        stem = os.path.splitext(os.path.basename(f))[0]
        outputs.append(_symremesh.expand_template(templates["report"], f) if templates.get("report")
                       else os.path.join(os.path.dirname(outputs[0]), stem + ".report.json"))
        outputs += [_symremesh.expand_template(templates[k], f) for k in ("planes_out", "proxy_map") if templates.get(k)]
        for p in outputs:
            folder, base = os.path.split(p)
            folders.setdefault(folder, set()).add(base)
    return folders


def _totals(entries, wall_seconds):
    done = [e for e in entries if e["exit_code"] == 0]
    rmsd = [e["result"]["rmsd"] for e in done if isinstance(e["result"].get("rmsd"), (int, float))]
    # The first plane's: the one the output is made symmetric in.
    sym = [e["result"]["symmetry_error"][0] for e in done
           if e["result"].get("symmetry_error") and isinstance(e["result"]["symmetry_error"][0], (int, float))]
    return {"files": len(entries), "succeeded": len(done), "failed": len(entries) - len(done),
            "skipped": sum(e["skipped"] for e in entries),
            "input_faces": sum(e["result"].get("input_faces", 0) for e in done),
            "output_faces": sum(e["result"].get("output_faces", 0) for e in done),
            "rmsd_mean": sum(rmsd) / len(rmsd) if rmsd else None, "rmsd_max": max(rmsd) if rmsd else None,
            "symmetry_error_max": max(sym) if sym else None,
            "seconds": sum(e["seconds"] for e in entries if not e["skipped"]), "wall_seconds": wall_seconds}


class _NoWorkerWatch(threading.Thread):
    """Cancels the batch's pending tasks once the cluster has had no worker for `timeout` seconds,
    so that a batch never waits for workers that are gone for good."""

    def __init__(self, client, futures, timeout, poll=1.0):
        super().__init__(daemon=True)
        self.client, self.futures, self.timeout, self.poll = client, futures, timeout, poll
        self.stop = threading.Event()
        self.fired = False

    def run(self):
        since = None
        while not self.stop.wait(self.poll):
            try:
                workers = len(self.client.scheduler_info().get("workers", {}))
            except Exception:  # the scheduler is unreachable: as good as no worker
                workers = 0
            if workers:
                since = None
                continue
            since = since or time.monotonic()
            if time.monotonic() - since >= self.timeout:
                self.fired = True
                pending = [f for f in self.futures if f.status == "pending"]
                if pending:
                    self.client.cancel(pending)
                return


def remesh_collection(paths: Sequence, output_template: str, *, client=None, planes="detect",
                      summary: Optional[str] = None, force: bool = False,
                      progress: Optional[Callable[[Dict[str, Any]], None]] = None,
                      no_worker_timeout: float = 300.0, **options) -> Dict[str, Any]:
    """Runs ``symremesh.run`` over files and folders on a Dask cluster, one task per file.

    ``paths``: files and folders (a folder gives its mesh files, sorted), as ``symremesh run``
    takes them; ``output_template`` and the path options ``report``, ``planes_out``, ``proxy_map``
    are templates with ``{name}`` (the input's file name without extension). Each file's report
    goes to ``report`` or ``<output folder>/{name}.report.json``; the summary to ``summary`` or
    ``<folder of the first output>/summary.json``. ``planes``: as run()'s. Other options: run()'s
    (faces, proxies, error, symmetry, ..., threads: 0 = the worker's cores shared among its
    threads). ``client``: a distributed.Client (default: the current one). ``progress(entry)`` is
    called on the client as each file finishes, with its summary entry.

    Existing outputs are refused (OutputError) unless ``force``, except a file's own outputs from a
    batch with the same settings: those are skipped when complete. Returns the summary (the dict
    written to summary.json): per file its exit code, error or figures and seconds, and the totals.
    Raises before any work for a bad option (ValueError), input (InputError) or output (OutputError),
    and ValueError for an option value a worker rejects (the batch then stops).
    """
    from distributed import KilledWorker, as_completed, get_client

    started = time.monotonic()
    # Settings: every option that changes the result goes into the hash (threads do not).
    for name in ("render", "force"):
        if name in options:
            raise ValueError("%s is not a batch option" % name)
    unknown = sorted(set(options) - set(RUN_OPTIONS) - set(PATH_TEMPLATES))
    if unknown:
        raise ValueError("unknown option '%s'" % unknown[0])
    templates = {k: options.pop(k) for k in PATH_TEMPLATES if k in options}
    templates = {k: os.fspath(v) for k, v in templates.items() if v}
    run_options = {k: v for k, v in options.items() if v is not None}
    run_planes, canonical_planes = _planes_setting(planes)
    settings = {"version": symremesh.__version__, "planes": canonical_planes,
                "options": {k: v for k, v in run_options.items() if k != "threads"}}
    options_hash = _digest(settings)
    output_template = os.fspath(output_template)

    # Plan: every check before any work; complete outputs of the same settings are skipped.
    files, jobs, entries = _plan(paths, output_template, templates, options_hash, force)
    summary_path = summary or os.path.join(os.path.dirname(_symremesh.expand_template(output_template, files[0])),
                                           "summary.json")
    previous = _read_json(summary_path) if os.path.exists(summary_path) else None
    resumed = isinstance(previous, dict) and previous.get("options_hash") == options_hash
    _symremesh.check_output_path(summary_path, force or resumed)
    staged_names = _output_names(files, output_template, templates)
    _remove_staged(staged_names)  # what a batch stopped while it wrote left behind
    for e in entries:
        if e is not None and progress:
            progress(e)

    # Run: one task per file; the client keeps only the futures and the entries.
    if jobs:
        if client is None:
            client = get_client()
        keys = ["symremesh-%s-%d" % (os.path.basename(j["input"]), j["index"]) for j in jobs]
        futures = client.map(remesh_file, jobs, planes=run_planes, options=run_options, key=keys, pure=False)
        by_key = {k: j for k, j in zip(keys, jobs)}
        watch = _NoWorkerWatch(client, futures, no_worker_timeout)
        watch.start()
        usage_error = None
        try:
            for future in as_completed(futures):
                job = by_key[future.key]
                if future.status == "finished":
                    entry = future.result()
                elif future.status == "cancelled":
                    entry = _entry(job, EXIT_FAILED, 0.0,
                                   "%s: not run: no worker for %g s" % (job["input"], no_worker_timeout))
                else:
                    error = future.exception()
                    if isinstance(error, KilledWorker):
                        message = "%s: its worker died on every attempt (killed, or out of memory)" % job["input"]
                    else:
                        message = "%s: internal error: %s" % (job["input"], error)
                    entry = _entry(job, EXIT_FAILED, 0.0, message)
                future.release()
                entries[job["index"]] = entry
                if progress:
                    progress(entry)
                if entry["exit_code"] == EXIT_USAGE and usage_error is None:
                    # A rejected option value fails every file alike: stop at the first.
                    usage_error = entry["error"]
                    client.cancel([f for f in futures if f.status == "pending"])
        finally:
            watch.stop.set()
            _remove_staged(staged_names)
        if usage_error is not None:
            raise ValueError(usage_error)

    # Summary.
    wall = time.monotonic() - started
    document = {"files": entries, "succeeded": sum(e["exit_code"] == 0 for e in entries),
                "failed": sum(e["exit_code"] != 0 for e in entries), "totals": _totals(entries, wall),
                "options_hash": options_hash, "settings": settings, "summary": summary_path}
    token = uuid.uuid4().hex[:16]
    _write_text_atomically(summary_path, json.dumps(_finite(document), indent=2, ensure_ascii=False) + "\n", token)
    return document


# --- python3 -m symremesh.batch ---

def _plane_argument(text: str):
    try:
        values = tuple(float(c) for c in text.split(","))
    except ValueError:
        values = ()
    if len(values) != 4:
        raise ValueError("--plane: expected nx,ny,nz,d, not '%s'" % text)
    return values


def _symmetry_argument(text: str):
    if text in ("auto", "off"):
        return text
    try:
        return float(text)
    except ValueError:
        raise ValueError("--symmetry: must be auto, off or a number in [0, 1], not '%s'" % text)


def _parser():
    import argparse

    p = argparse.ArgumentParser(
        prog="python3 -m symremesh.batch",
        description="symremesh run's batch mode on a Dask cluster, one task per file (docs/cluster.md). "
                    "Inputs and outputs must be on a filesystem every worker shares.")
    p.add_argument("inputs", nargs="+", metavar="INPUT", help="mesh files and folders")
    p.add_argument("-o", dest="output", required=True, help="output template, e.g. low/{name}.ply")
    where = p.add_mutually_exclusive_group()
    where.add_argument("--scheduler", metavar="ADDRESS", help="a running Dask scheduler, e.g. tcp://head:8786")
    where.add_argument("--workers", type=int, metavar="N",
                       help="a local cluster of N worker processes of one thread each (default: one per core)")
    p.add_argument("--memory-limit", default="auto",
                   help="local cluster: memory per worker (e.g. 4GB); a worker over it is restarted and its file retried")
    p.add_argument("--retries", type=int, default=3,
                   help="local cluster: how many more times a file runs after its worker died (default 3)")
    p.add_argument("--no-worker-timeout", type=float, default=300.0, metavar="SECONDS",
                   help="record the remaining files as failed after this long without a worker (default 300)")
    p.add_argument("--summary", help="summary JSON (default: summary.json beside the outputs)")
    p.add_argument("--force", "-f", action="store_true", help="overwrite existing output files")
    p.add_argument("--quiet", "-q", action="store_true", help="no progress bar")
    size = p.add_mutually_exclusive_group()
    size.add_argument("--proxies", "-k", type=int)
    size.add_argument("--faces", type=int)
    size.add_argument("--error", type=float)
    p.add_argument("--symmetry", type=str)
    p.add_argument("--planes", metavar="FILE")
    p.add_argument("--plane", action="append", default=[], metavar="nx,ny,nz,d")
    p.add_argument("--no-symmetry", action="store_true")
    for name in ("planes-out", "report", "proxy-map"):
        p.add_argument("--" + name, metavar="TEMPLATE")
    p.add_argument("--no-attributes", action="store_true")
    for name, kind in (("iterations", int), ("alpha", float), ("seed", int), ("support-distance", float),
                       ("mirror-tolerance", float), ("chord-error", float), ("fit-iterations", int),
                       ("grid", int), ("max-planes", int), ("threads", int)):
        p.add_argument("--" + name, type=kind)
    return p


def _options_from(args) -> Dict[str, Any]:
    options = {k: getattr(args, k) for k in ("proxies", "faces", "error", "iterations", "alpha", "seed",
                                             "support_distance", "mirror_tolerance", "chord_error",
                                             "fit_iterations", "grid", "max_planes", "threads",
                                             "planes_out", "report", "proxy_map")}
    if args.symmetry is not None:
        options["symmetry"] = _symmetry_argument(args.symmetry)
    if args.no_attributes:
        options["attributes"] = False
    return {k: v for k, v in options.items() if v is not None}


def _planes_from(args):
    if args.no_symmetry and (args.planes or args.plane):
        raise ValueError("--no-symmetry contradicts --planes/--plane")
    if args.no_symmetry:
        return None
    given = [_plane_argument(t) for t in args.plane]
    if args.planes and given:
        canonical, _ = _planes_setting(args.planes)
        return [*canonical, *given]
    if args.planes:
        return args.planes
    return given or "detect"


def main(argv: Optional[List[str]] = None) -> int:
    import sys

    args = _parser().parse_args(argv)
    say = lambda message: print("symremesh.batch: " + message, file=sys.stderr)
    cluster = client = None
    try:
        options = _options_from(args)
        planes = _planes_from(args)
        import dask
        from distributed import Client, LocalCluster
        # A loaded machine answers slowly: Dask's default timeouts end connections (and print
        # their unretrieved TimeoutError on exit) where waiting would have done.
        dask.config.set({"distributed.comm.timeouts.connect": "120s", "distributed.comm.timeouts.tcp": "300s"})
        if args.scheduler:
            client = Client(args.scheduler)
        else:
            workers = args.workers or len(os.sched_getaffinity(0))
            if workers < 1:
                raise ValueError("--workers must be at least 1")
            # The scheduler is in this process: the retry bound is set here.
            dask.config.set({"distributed.scheduler.allowed-failures": args.retries})
            cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                                   memory_limit=args.memory_limit, dashboard_address=None)
            client = Client(cluster)
        bar = None
        failed = [0]

        def progress(entry):
            nonlocal bar
            failed[0] += entry["exit_code"] != 0
            if bar is None and not args.quiet:
                # Made at the first file, so that an error found before any work prints alone.
                from tqdm import tqdm
                bar = tqdm(total=len(_symremesh.expand_inputs(args.inputs)), unit="file", file=sys.stderr,
                           dynamic_ncols=True)
            if bar is not None:
                bar.update(1)
                bar.set_postfix_str("failed %d" % failed[0], refresh=False)
            if entry["exit_code"] != 0:
                (bar.write if bar is not None else print)("symremesh.batch: failed: " + entry["error"],
                                                          file=sys.stderr)

        try:
            document = remesh_collection(args.inputs, args.output, client=client, planes=planes,
                                         summary=args.summary, force=args.force, progress=progress,
                                         no_worker_timeout=args.no_worker_timeout, **options)
        finally:
            if bar is not None:
                bar.close()
        t = document["totals"]
        if not args.quiet:
            say("%d of %d files done (%d skipped), %d failed; summary: %s"
                % (t["succeeded"], t["files"], t["skipped"], t["failed"], document["summary"]))
        return 0 if t["failed"] == 0 else EXIT_FAILED
    except symremesh.InputError as e:
        say(str(e))
        return EXIT_INPUT
    except symremesh.OutputError as e:
        say(str(e))
        return EXIT_OUTPUT
    except ValueError as e:
        say(str(e))
        return EXIT_USAGE
    except (symremesh.Error, OSError) as e:
        say(str(e))
        return EXIT_FAILED
    finally:
        if client is not None:
            client.close(timeout=120)
        if cluster is not None:
            cluster.close(timeout=120)


if __name__ == "__main__":
    import sys

    # Run as `python3 -m symremesh.batch`: the tasks must be the functions of the importable module
    # symremesh.batch, which the workers import, not those of __main__.
    from symremesh.batch import main as _main

    sys.exit(_main())
