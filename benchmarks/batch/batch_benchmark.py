"""symremesh.batch on a LocalCluster: wall time with 1 and with 2 worker processes of one thread
each over a folder of meshes (by default the 40 ShapeNet soups of ../shared/meshes/shapenet), the
speed-up, and the scheduler's overhead per file (docs/cluster.md).

The overhead is measured twice: as the wall time per task of trivial tasks (a function that
returns a small dict) sent the way the batch sends files, and on the real runs as
(workers x wall - the sum of the files' own seconds) / files, which also counts the workers' idle
tail at the end of the batch.

    PYTHONPATH=build/pipeline/python /usr/bin/python3 benchmarks/batch/batch_benchmark.py \\
        [--meshes DIR] [--workers 1 2] [--trivial 500] [--json out.json] [run options as key=value]
"""

import argparse
import json
import os
import platform
import shutil
import sys
import tempfile
import time


def trivial(i):
    return {"index": i, "exit_code": 0}


def parse_option(text):
    key, _, value = text.partition("=")
    for kind in (int, float):
        try:
            return key, kind(value)
        except ValueError:
            pass
    return key, value


def cpu_model():
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or platform.machine()


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--meshes", default=os.path.join(here, "..", "..", "..", "shared", "meshes", "shapenet"))
    p.add_argument("--workers", type=int, nargs="+", default=[1, 2])
    p.add_argument("--trivial", type=int, default=500, help="trivial tasks for the overhead (0 = skip)")
    p.add_argument("--json", help="write the figures here")
    p.add_argument("options", nargs="*", help="run options, e.g. faces=1000 (default: run's defaults)")
    args = p.parse_args()

    import dask
    from distributed import Client, LocalCluster, as_completed

    from symremesh.batch import remesh_collection

    options = dict(parse_option(o) for o in args.options)
    meshes = os.path.abspath(args.meshes)
    figures = {"meshes": meshes, "files": None, "options": options, "runs": [],
               "machine": "%s, %d cores, %s" % (cpu_model(), os.cpu_count(), platform.platform()),
               "date": time.strftime("%Y-%m-%d"), "command": " ".join([sys.executable] + sys.argv)}
    for workers in args.workers:
        out = tempfile.mkdtemp(prefix="batch-bench-")
        try:
            with dask.config.set({"distributed.scheduler.allowed-failures": 3}):
                cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, host="127.0.0.1",
                                       dashboard_address=None)
                client = Client(cluster)
            try:
                # Every worker imports symremesh before the clock starts, as a long batch amortises it.
                client.run(lambda: __import__("symremesh.batch"))
                start = time.monotonic()
                summary = remesh_collection([meshes], os.path.join(out, "{name}.ply"), client=client,
                                            threads=1, **options)
                wall = time.monotonic() - start
                task_seconds = sum(e["seconds"] for e in summary["files"])
                files = len(summary["files"])
                run = {"workers": workers, "wall_seconds": wall, "task_seconds": task_seconds,
                       "failed": summary["failed"],
                       "overhead_per_file_ms": 1000.0 * (workers * wall - task_seconds) / files}
                if args.trivial and workers == max(args.workers):
                    client.submit(trivial, -1, pure=False).result()
                    start = time.monotonic()
                    futures = client.map(trivial, range(args.trivial), pure=False)
                    for f in as_completed(futures):
                        f.result()
                        f.release()
                    run["trivial_tasks"] = args.trivial
                    run["trivial_ms_per_task"] = 1000.0 * (time.monotonic() - start) / args.trivial
                figures["files"] = files
                figures["runs"].append(run)
                print(json.dumps(run), file=sys.stderr)
            finally:
                client.close()
                cluster.close()
        finally:
            shutil.rmtree(out, ignore_errors=True)
    walls = {r["workers"]: r["wall_seconds"] for r in figures["runs"]}
    if 1 in walls and 2 in walls:
        figures["speedup_2_over_1"] = walls[1] / walls[2]
    text = json.dumps(figures, indent=2)
    print(text)
    if args.json:
        with open(args.json, "w") as f:
            f.write(text + "\n")


if __name__ == "__main__":
    main()
