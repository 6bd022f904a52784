#!/usr/bin/env python3
"""The peers at equal face count: symremesh beside the common simplifiers (docs/benchmarks.md).

    benchmarks/peers/peers.py [--out FILE.md] [--json FILE.json] [--meshes a,b,...] [--soups N]
        [--budgets 200,500,2000] [--methods ours,ours-plain,...] [--bin build/pipeline/symremesh]
        [--peer-bin build/benchmarks/peers/peer_simplify] [--work out/peers] [--jobs 1]
        [--samples 100000] [--timeout 3600] [--render-only]

For each mesh: `peer_simplify repair` writes the repaired 2-manifold input once (every method,
ours included, is given that file and every output is measured against it), one `symremesh
detect` gives the planes. For each budget (or all faces where the input has fewer) every method
whose prerequisites exist runs (the others are skipped with a line saying why), is timed, and its
output is measured by `symremesh evaluate INPUT OUTPUT --planes PLANES`: faces, RMSD, Hausdorff,
symmetry error and the share of vertices with an exact mirror partner (top plane), validity.

Methods: ours (`symremesh run IN -o OUT --faces N`), ours-plain (the same with --no-symmetry),
cgal-lt and cgal-vsa and meshopt (peer_simplify), open3d (o3d_simplify.py under --python),
blender (blender_decimate.py in `blender -b`, with its symmetry option where the top plane is an
axis plane through the origin). `seconds` is the simplification itself as the method reports it
(ours: the report's detect and remesh stages, i.e. without reading, repair, writing and the
evaluation); `process s` is the wall-clock time of the whole process.

Writes FILE.md (per mesh and budget a row per method, then the targets: ours / best peer) and
FILE.json (everything, for plot_peers.py). Python 3 standard library only.
"""
import argparse
import concurrent.futures
import datetime
import json
import math
import os
import platform
import shlex
import shutil
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
DEFAULT_MESHES = ["stanford-bunny", "igea", "nefertiti", "face", "max-planck-decimated", "spot", "cow",
                  "fandisk", "cheburashka", "homer", "suzanne", "teapot"]
METHODS = ["ours", "ours-plain", "cgal-lt", "open3d", "meshopt", "blender", "cgal-vsa"]
PEERS = ["cgal-lt", "open3d", "meshopt", "blender", "cgal-vsa"]
LABELS = {"ours": "symremesh", "ours-plain": "symremesh --no-symmetry", "cgal-lt": "CGAL Lindstrom-Turk",
          "open3d": "Open3D QEM", "meshopt": "meshoptimizer", "blender": "Blender Decimate",
          "cgal-vsa": "CGAL VSA"}
# A peer counts as "best" only at most this far above the budget (a method that stalls above it
# keeps more faces and so more accuracy).
BUDGET_SLACK = 1.03
# Blender's symmetry option mirrors about an axis plane through the object's origin: used where the
# top plane is one within these tolerances (radians; fraction of the diagonal).
AXIS_ANGLE, AXIS_OFFSET = 1e-3, 1e-4


def relative(text):
    """Paths inside the source tree and its ../shared written relative to the tree."""
    return text.replace(ROOT + os.sep, "").replace(os.path.dirname(ROOT) + os.sep + "shared" + os.sep, "../shared/")


def log(msg):
    print("peers: " + msg, file=sys.stderr, flush=True)


def run(cmd, timeout, cwd=None):
    """Runs cmd; returns (exit code or None on timeout, stdout, stderr, wall seconds)."""
    start = time.perf_counter()
    try:
        p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, timeout=timeout, cwd=cwd)
        return p.returncode, p.stdout, p.stderr, time.perf_counter() - start
    except subprocess.TimeoutExpired as e:
        out = e.stdout.decode() if isinstance(e.stdout, bytes) else (e.stdout or "")
        return None, out, "", time.perf_counter() - start


def last_json_line(text):
    for line in reversed(text.strip().splitlines()):
        line = line.strip()
        if line.startswith("{"):
            try:
                return json.loads(line)
            except ValueError:
                continue
    return None


def last_line(text):
    lines = [l for l in text.strip().splitlines() if l.strip()]
    return lines[-1][:200] if lines else ""


# ---- prerequisites ----

def available_methods(args, wanted):
    """{method: None if it can run, else why not}."""
    why = {}
    peer = os.path.isfile(args.peer_bin) and os.access(args.peer_bin, os.X_OK)
    peer_methods = []
    if peer:
        code, out, _, _ = run([args.peer_bin, "--methods"], 60)
        peer_methods = out.split() if code == 0 else []
    for m in wanted:
        if m in ("ours", "ours-plain"):
            why[m] = None if os.access(args.bin, os.X_OK) else "no symremesh binary at " + args.bin
        elif m in ("cgal-lt", "cgal-vsa", "meshopt"):
            if not peer:
                why[m] = "no peer_simplify at %s (cmake --build build --target peer_simplify)" % args.peer_bin
            elif m not in peer_methods:
                why[m] = ("peer_simplify was built without meshoptimizer (benchmarks/peers/install-peers, "
                          "then re-run cmake)")
            else:
                why[m] = None
        elif m == "open3d":
            code, _, _, _ = run([args.python, "-c", "import open3d"], 120)
            why[m] = None if code == 0 else "%s cannot import open3d (benchmarks/peers/install-peers)" % args.python
        elif m == "blender":
            why[m] = None if shutil.which(args.blender) else "no %s on PATH (benchmarks/peers/install-peers)" % args.blender
    return why


# ---- one mesh ----

def blender_axis(plane, diagonal):
    """X, Y or Z where the plane is that axis plane through the origin, else None."""
    n = plane["normal"]
    norm = math.sqrt(sum(c * c for c in n))
    for i, name in enumerate("XYZ"):
        if abs(n[i]) / norm >= math.cos(AXIS_ANGLE) and abs(plane["offset"] / norm) <= AXIS_OFFSET * diagonal:
            return name
    return None


def obj_diagonal(path):
    """The bounding-box diagonal of an OBJ file's vertices."""
    lo, hi = [math.inf] * 3, [-math.inf] * 3
    with open(path) as f:
        for line in f:
            if line.startswith("v "):
                x = [float(c) for c in line.split()[1:4]]
                lo = [min(a, b) for a, b in zip(lo, x)]
                hi = [max(a, b) for a, b in zip(hi, x)]
    return math.sqrt(sum((b - a) ** 2 for a, b in zip(lo, hi)))


def ours_seconds(report):
    """The simplification in a `symremesh run` report: every stage but reading, repair, writing,
    evaluation and pictures."""
    timings = report.get("timings", {})
    skip = ("read", "repair", "write", "evaluate", "pictures", "total")
    return sum(v for k, v in timings.items() if not any(k.startswith(s) for s in skip))


def simplify(args, method, mesh, budget, work, axis):
    """Runs one method; returns the row's run part: output path, faces/seconds as reported, notes."""
    src = mesh["input"]
    stem = os.path.join(work, "%s-%d" % (method, budget))
    row = {"method": method, "budget": budget}
    if method in ("ours", "ours-plain"):
        out, report = stem + ".ply", stem + ".report.json"
        cmd = [args.bin, "run", src, "-o", out, "--faces", str(budget), "--report", report, "--quiet", "--force"]
        if method == "ours-plain":
            cmd.append("--no-symmetry")
    elif method in ("cgal-lt", "cgal-vsa", "meshopt"):
        out = stem + ".obj"
        cmd = [args.peer_bin, method, src, out, "--faces", str(budget)]
    elif method == "open3d":
        out = stem + ".obj"
        cmd = [args.python, os.path.join(HERE, "o3d_simplify.py"), src, out, str(budget)]
    else:  # blender
        out = stem + ".obj"
        cmd = [args.blender, "-b", "--factory-startup", "--python-exit-code", "1", "--python",
               os.path.join(HERE, "blender_decimate.py"), "--", src, out, str(budget)] + ([axis] if axis else [])
    row["command"] = relative(" ".join(shlex.quote(c) for c in cmd))
    if os.path.exists(out):
        os.remove(out)
    code, stdout, stderr, wall = run(cmd, args.timeout)
    row["process_seconds"] = wall
    if code is None:
        row["failure"] = "timed out after %d s" % args.timeout
        return row, None
    if code != 0 or not os.path.exists(out):
        row["failure"] = "exit %s: %s" % (code, last_line(stderr) or last_line(stdout))
        return row, None
    if method in ("ours", "ours-plain"):
        with open(report) as f:
            rep = json.load(f)
        row["seconds"] = ours_seconds(rep)
        remesh = rep.get("remesh", {})
        row["proxies"] = remesh.get("proxies_made", remesh.get("proxies"))
        notes = [w for w in remesh.get("warnings", []) if isinstance(w, str)]
        if rep.get("meshing", {}).get("fell_back_to_input"):
            notes.append("meshing fell back to the input")
        if notes:
            row["note"] = "; ".join(notes)
    else:
        line = last_json_line(stdout) or {}
        row["seconds"] = line.get("seconds")
        for key in ("note", "proxies", "ratio", "tries", "symmetry_axis", "result_error", "version"):
            if line.get(key) is not None:
                row[key] = line[key]
    return row, out


def evaluate(args, mesh, output, stem, axis=None):
    """`symremesh evaluate` about the planes; with `axis`, also about that axis plane through the origin
    (last)."""
    out = stem + ".eval.json"
    cmd = [args.bin, "evaluate", mesh["input"], output, "--samples", str(args.samples), "-o", out, "--force",
           "--quiet"]
    if mesh["planes_file"]:
        cmd += ["--planes", mesh["planes_file"]]
    if axis:
        cmd += ["--plane", {"X": "1,0,0,0", "Y": "0,1,0,0", "Z": "0,0,1,0"}[axis]]
    code, _, stderr, _ = run(cmd, args.timeout)
    if code != 0:
        return None, "evaluate exit %s: %s" % (code, last_line(stderr))
    with open(out) as f:
        return json.load(f), None


def validity(ev):
    """(valid, text): an oriented 2-manifold without degenerate faces or self-intersections."""
    r = ev["result"]
    problems = []
    if not r["manifold"]:
        problems.append("non-manifold")
    elif not r["oriented"]:
        problems.append("misoriented")
    if r["degenerate_faces"]:
        problems.append("%d degenerate" % r["degenerate_faces"])
    if r["self_intersecting"] is True:
        problems.append("self-intersecting")
    elif r["self_intersecting"] is None and not problems:
        problems.append("self-intersection untested")
    text = "yes" if not problems else "no: " + ", ".join(problems)
    if r["components"] != ev["original"]["components"]:
        text += "; %d pieces (input %d)" % (r["components"], ev["original"]["components"])
    return not problems, text


def first(values):
    return values[0] if values else None


def run_mesh(args, name, path, why):
    """All budgets and methods on one mesh; returns its JSON record."""
    work = os.path.join(args.work, name)
    os.makedirs(work, exist_ok=True)
    record = {"name": name, "source": relative(path), "budgets": []}
    # Phase 1: the repaired input, its planes.
    repaired = os.path.join(work, "input.obj")
    code, out, err, _ = run([args.peer_bin, "repair", path, repaired], args.timeout)
    if code != 0:
        record["failure"] = "repair failed: " + last_line(err)
        log(name + ": " + record["failure"])
        return record
    record["input_faces"] = json.loads(out.strip().splitlines()[-1])["faces"]
    planes_file = os.path.join(work, "planes.json")
    code, _, err, wall = run([args.bin, "detect", repaired, "-o", planes_file, "--quiet", "--force"], args.timeout)
    if code != 0:
        record["failure"] = "detect failed: " + last_line(err)
        log(name + ": " + record["failure"])
        return record
    with open(planes_file) as f:
        planes = json.load(f).get("planes", [])
    record["planes"] = [{"normal": p["normal"], "offset": p["offset"]} for p in planes]
    record["detect_seconds"] = wall
    mesh = {"input": repaired, "planes_file": planes_file if planes else None}
    record["diagonal"] = obj_diagonal(repaired)
    axis = blender_axis(planes[0], record["diagonal"]) if planes else None
    record["blender_axis"] = axis
    log("%s: %d faces, %d plane(s)" % (name, record["input_faces"], len(planes)))

    for budget_asked in args.budgets:
        budget = min(budget_asked, record["input_faces"])
        entry = {"budget": budget, "asked": budget_asked, "rows": []}
        for method in args.methods:
            if why.get(method):
                continue
            row, output = simplify(args, method, mesh, budget, work, axis)
            if output:
                # Blender's symmetric mode mirrors in the exact axis plane, which the detected plane is
                # only near: its partners are counted about the plane it used.
                mirrored_in = axis if method == "blender" else None
                ev, failure = evaluate(args, mesh, output, os.path.join(work, "%s-%d" % (method, budget)),
                                       mirrored_in)
                if failure:
                    row["failure"] = failure
                else:
                    record["input_symmetry_error"] = first(ev["symmetry_error_original"])
                    row["faces"] = ev["result"]["faces"]
                    row["rmsd"] = ev["rmsd"]
                    row["hausdorff"] = ev["hausdorff"]
                    row["symmetry_error"] = first(ev["symmetry_error"])
                    k = -1 if mirrored_in else 0
                    for key in ("paired_fraction", "supported_paired_fraction", "supported_vertex_fraction"):
                        values = ev.get(key, [])
                        row[key] = values[k] if values else None
                    if mirrored_in:
                        row["paired_about"] = mirrored_in.lower() + " = 0"
                    row["valid"], row["validity"] = validity(ev)
            entry["rows"].append(row)
            log("%s @ %d: %-10s %s" % (name, budget, method, row.get("failure") or
                                        "%d faces, RMSD %s, %.2f s" % (row["faces"], sci(row["rmsd"]),
                                                                       row["seconds"] or 0.0)))
        record["budgets"].append(entry)
        if budget < budget_asked:
            break  # every larger budget is all faces too
    return record


# ---- the Markdown ----

def sci(x):
    if x is None:
        return "—"
    if x == 0:
        return "0"
    m, e = ("%.2e" % x).split("e")
    return "%se%d" % (m, int(e))


def frac(x):
    return "—" if x is None else ("%.3f" % x)


def seconds(x):
    if x is None:
        return "—"
    return "%.3f" % x if x < 1 else "%.2f" % x


def best_peer(entry):
    """The peer with the lowest RMSD among those at most BUDGET_SLACK above the budget."""
    rows = [r for r in entry["rows"] if r["method"] in PEERS and r.get("rmsd") is not None
            and r["faces"] <= BUDGET_SLACK * entry["budget"]]
    return min(rows, key=lambda r: r["rmsd"]) if rows else None


def targets(record, entry):
    """The issue's targets for one mesh and budget (None where a side is missing)."""
    if entry["budget"] < entry["asked"]:
        return {"all_faces": True}  # the peers return the input itself: nothing to compare
    best = best_peer(entry)
    by = {r["method"]: r for r in entry["rows"]}
    t = {"best": best["method"] if best else None, "best_rmsd": best["rmsd"] if best else None}
    if not best:
        return t
    limit = BUDGET_SLACK * entry["budget"]  # ours above it is not met whatever its RMSD
    plain = by.get("ours-plain")
    if plain and plain.get("rmsd") is not None:
        t["plain_ratio"] = plain["rmsd"] / best["rmsd"]
        t["plain_met"] = t["plain_ratio"] <= 1.0 and plain["faces"] <= limit
        if plain["faces"] > limit:
            t["plain_faces_over"] = plain["faces"]
    ours = by.get("ours")
    if ours and ours.get("rmsd") is not None:
        t["ours_ratio"] = ours["rmsd"] / best["rmsd"]
        if ours["faces"] > limit:
            t["ours_faces_over"] = ours["faces"]
        bound = 1.05 * best["rmsd"]
        s_in = record.get("input_symmetry_error")
        if (ours.get("symmetry_error") is not None and best.get("symmetry_error") and s_in is not None
                and ours["symmetry_error"] <= 0.5 * best["symmetry_error"]):
            bound = 1.05 * math.sqrt(best["rmsd"] ** 2 + (s_in / 2) ** 2)
            t["symmetric"] = True
        t["ours_symmetry_ratio"] = (ours["symmetry_error"] / best["symmetry_error"]
                                    if ours.get("symmetry_error") is not None and best.get("symmetry_error") else None)
        t["ours_bound"] = bound
        t["ours_met"] = ours["rmsd"] <= bound and ours["faces"] <= limit
    return t


def markdown(doc):
    lines = []
    lines.append("Run %s on %s (load average %.2f at the start, %.0f min); `%s`." % (
        doc["date"], doc["machine"], doc["load"], doc["minutes"], doc["command"]))
    for m, reason in doc["skipped"].items():
        lines.append("")
        lines.append("Skipped %s: %s." % (LABELS.get(m, m), reason))
    lines.append("")
    lines.append("RMSD, Hausdorff and symmetry error over the repaired input's bounding-box diagonal; symmetry error "
                 "and paired (the share of output vertices with an exact mirror partner, 1e-9 of the diagonal) about "
                 "the top detected plane; supp. paired: the same among the vertices whose reflection lies within 0.01 "
                 "of the diagonal of the input (that share in brackets). s: the simplification as the method reports "
                 "it (ours: detection and remesh, with its search for the face count); process s: the whole process "
                 "(also reading, repair, writing; ours also its own evaluation).")
    for record in doc["meshes"]:
        lines.append("")
        if record.get("failure"):
            lines.append("**%s**: %s" % (record["name"], record["failure"]))
            continue
        extra = ""
        if record.get("planes"):
            p = record["planes"][0]
            extra = "; top plane n = (%s), d = %s" % (", ".join("%.4f" % c for c in p["normal"]), "%.3g" % p["offset"])
            extra += "; input symmetry error %s" % sci(record.get("input_symmetry_error"))
            extra += "; Blender symmetry axis %s" % (record.get("blender_axis") or "none (not an axis plane through 0)")
        else:
            extra = "; no plane detected"
        lines.append("**%s** (%d faces%s)" % (record["name"], record["input_faces"], extra))
        lines.append("")
        lines.append("| budget | method | faces | s | process s | RMSD | Hausdorff | sym. err. | paired | supp. paired | valid |")
        lines.append("|---|---|---|---|---|---|---|---|---|---|---|")
        for entry in record["budgets"]:
            budget = "%d" % entry["budget"] + ("" if entry["budget"] == entry["asked"] else " (all)")
            for r in entry["rows"]:
                if r.get("failure"):
                    lines.append("| %s | %s | — | — | %s | — | — | — | — | — | failed: %s |" % (
                        budget, LABELS[r["method"]], seconds(r.get("process_seconds")),
                        r["failure"].replace("|", "/")))
                    continue
                valid = r["validity"] + ("; " + r["note"] if r.get("note") else "")
                if r.get("paired_about"):
                    valid += "; symmetry on, paired about %s" % r["paired_about"]
                supp = ("%s (%s)" % (frac(r["supported_paired_fraction"]), frac(r["supported_vertex_fraction"]))
                        if r.get("supported_vertex_fraction") is not None else "—")
                lines.append("| %s | %s | %d | %s | %s | %s | %s | %s | %s | %s | %s |" % (
                    budget, LABELS[r["method"]], r["faces"], seconds(r.get("seconds")),
                    seconds(r.get("process_seconds")), sci(r["rmsd"]), sci(r["hausdorff"]), sci(r["symmetry_error"]),
                    frac(r["paired_fraction"]), supp, valid.replace("|", "/")))
    # Targets.
    lines.append("")
    lines.append("**Targets** (best peer: the lowest RMSD of the peers with at most %d %% more faces than the budget; "
                 "--no-symmetry ≤ 1.0× its RMSD; the default ≤ 1.05×, or where the default's symmetry error is "
                 "≤ 0.5× the best peer's, ≤ 1.05 × √(best² + (s_in/2)²) with s_in the input's symmetry error; "
                 "ours with more faces than that slack allows does not meet a target, its face count in brackets):"
                 % round(100 * (BUDGET_SLACK - 1)))
    lines.append("")
    lines.append("| mesh | budget | best peer | its RMSD | --no-symmetry / best | met | default / best | sym. / best's | bound / best | met |")
    lines.append("|---|---|---|---|---|---|---|---|---|---|")
    met = {"plain": [0, 0], "ours": [0, 0]}
    for record in doc["meshes"]:
        for entry in record.get("budgets", []):
            t = entry["targets"]
            if t.get("all_faces"):
                continue
            if not t.get("best"):
                lines.append("| %s | %d | — | — | — | — | — | — | — | — |" % (record["name"], entry["budget"]))
                continue
            def ratio(key):
                return "—" if t.get(key) is None else "%.2f" % t[key]
            def yes(key, tally):
                if t.get(key) is None:
                    return "—"
                met[tally][1] += 1
                met[tally][0] += 1 if t[key] else 0
                over = t.get(tally + "_faces_over")
                return "yes" if t[key] else "**no**" + (" (%d faces)" % over if over else "")
            lines.append("| %s | %d | %s | %s | %s | %s | %s | %s | %s | %s |" % (
                record["name"], entry["budget"], LABELS[t["best"]], sci(t["best_rmsd"]), ratio("plain_ratio"),
                yes("plain_met", "plain"), ratio("ours_ratio"), ratio("ours_symmetry_ratio"),
                "—" if t.get("ours_bound") is None else "%.2f" % (t["ours_bound"] / t["best_rmsd"]),
                yes("ours_met", "ours")))
    lines.append("")
    lines.append("Targets met: --no-symmetry %d of %d, default %d of %d (budgets that are all of the input's faces, "
                 "where the peers return the input itself, are left out)."
                 % (met["plain"][0], met["plain"][1], met["ours"][0], met["ours"][1]))
    return "\n".join(lines) + "\n"


def write(path, text):
    """Writes a file atomically (a temporary file renamed into place)."""
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    with open(path + ".tmp", "w") as f:
        f.write(text)
    os.replace(path + ".tmp", path)


def machine():
    model = platform.processor() or "unknown CPU"
    try:
        out = subprocess.run(["lscpu"], stdout=subprocess.PIPE, text=True).stdout
        for line in out.splitlines():
            if line.startswith("Model name:"):
                model = line.split(":", 1)[1].strip()
    except OSError:
        pass
    system = platform.system()
    try:
        with open("/etc/debian_version") as f:
            system = "Debian " + f.read().strip()
    except OSError:
        pass
    return "%s, %d cores, %s" % (model, os.cpu_count() or 0, system)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--out", default=os.path.join(ROOT, "out", "peers", "peers.md"), help="Markdown file to write")
    ap.add_argument("--json", help="JSON file to write (default: FILE.json beside --out)")
    ap.add_argument("--meshes", help="comma-separated names in --mesh-dir (without extension) or paths; "
                                     "default: " + ",".join(DEFAULT_MESHES))
    ap.add_argument("--mesh-dir", default=os.environ.get("SYMREMESH_MESHES",
                                                         os.path.join(os.path.dirname(ROOT), "shared", "meshes")))
    ap.add_argument("--soups", type=int, default=0, help="also the first N ShapeNet soups of MESH_DIR/shapenet")
    ap.add_argument("--budgets", default="200,500,2000", help="face budgets (all faces where the input has fewer)")
    ap.add_argument("--methods", default=",".join(METHODS), help="of " + ",".join(METHODS))
    ap.add_argument("--bin", default=os.path.join(ROOT, "build", "pipeline", "symremesh"), help="symremesh binary")
    ap.add_argument("--peer-bin", default=os.path.join(ROOT, "build", "benchmarks", "peers", "peer_simplify"))
    ap.add_argument("--python", default="/usr/bin/python3", help="the Python with open3d (Debian's)")
    ap.add_argument("--blender", default="blender")
    ap.add_argument("--work", default=os.path.join(ROOT, "out", "peers", "work"), help="folder for the outputs")
    ap.add_argument("--jobs", type=int, default=1, help="meshes at a time")
    ap.add_argument("--samples", type=int, default=100000, help="evaluation samples per surface")
    ap.add_argument("--timeout", type=int, default=3600, help="seconds per process")
    ap.add_argument("--render-only", action="store_true",
                    help="write --out from an existing --json (no runs): the tables of a past run")
    args = ap.parse_args()
    args.budgets = sorted(int(b) for b in args.budgets.split(","))
    args.methods = [m.strip() for m in args.methods.split(",") if m.strip()]
    for m in args.methods:
        if m not in METHODS:
            ap.error("unknown method %s (of %s)" % (m, ", ".join(METHODS)))
    args.bin, args.peer_bin, args.work = (os.path.abspath(p) for p in (args.bin, args.peer_bin, args.work))
    json_path = args.json or os.path.splitext(args.out)[0] + ".json"
    if args.render_only:
        with open(json_path) as f:
            doc = json.load(f)
        for record in doc["meshes"]:
            for entry in record.get("budgets", []):
                entry["targets"] = targets(record, entry)
        write(args.out, markdown(doc))
        log("wrote %s from %s" % (args.out, json_path))
        return

    # The meshes.
    meshes = []
    names = args.meshes.split(",") if args.meshes else DEFAULT_MESHES
    for n in names:
        n = n.strip()
        if os.path.isfile(n):
            meshes.append((os.path.splitext(os.path.basename(n))[0], os.path.abspath(n)))
            continue
        found = [os.path.join(args.mesh_dir, n + ext) for ext in (".obj", ".ply", ".off", ".stl")
                 if os.path.isfile(os.path.join(args.mesh_dir, n + ext))]
        if not found:
            ap.error("no mesh %s in %s" % (n, args.mesh_dir))
        meshes.append((n, found[0]))
    if args.soups:
        soup_dir = os.path.join(args.mesh_dir, "shapenet")
        soups = sorted(f for f in os.listdir(soup_dir) if f.endswith(".obj"))[:args.soups]
        meshes += [("shapenet-" + f[:8], os.path.join(soup_dir, f)) for f in soups]

    why = available_methods(args, args.methods)
    for m, reason in why.items():
        if reason:
            log("skip %s: %s" % (m, reason))
    if not os.access(args.bin, os.X_OK) or not os.access(args.peer_bin, os.X_OK):
        sys.exit("peers: symremesh (%s) and peer_simplify (%s) are needed for the inputs and the evaluation"
                 % (args.bin, args.peer_bin))

    started = datetime.datetime.now(datetime.timezone.utc)
    load = os.getloadavg()[0]
    with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, args.jobs)) as pool:
        records = list(pool.map(lambda m: run_mesh(args, m[0], m[1], why), meshes))
    for record in records:
        for entry in record.get("budgets", []):
            entry["targets"] = targets(record, entry)
    doc = {"date": started.strftime("%Y-%m-%d %H:%M UTC"), "machine": machine(),
           "command": " ".join(shlex.quote(a) for a in ["benchmarks/peers/peers.py"] + sys.argv[1:]),
           "load": load, "minutes": (datetime.datetime.now(datetime.timezone.utc) - started).total_seconds() / 60,
           "skipped": {m: r for m, r in why.items() if r}, "meshes": records}
    write(json_path, json.dumps(doc, indent=1) + "\n")
    write(args.out, markdown(doc))
    log("wrote %s and %s (%.1f min)" % (args.out, json_path, doc["minutes"]))


if __name__ == "__main__":
    main()
