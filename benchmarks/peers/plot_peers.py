#!/usr/bin/env python3
"""RMSD against faces per mesh, log-log, from the JSON of peers.py (docs/benchmarks.md).

    plot_peers.py PEERS.json OUT.png

One panel per mesh, one line per method over the budgets below the input's face count (each point
at the faces the method actually made); ours in solid lines, the peers dashed. Needs matplotlib (python3-matplotlib,
benchmarks/peers/install-peers).
"""
import json
import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import matplotlib.ticker  # noqa: E402

STYLE = {  # method: (label, colour, marker, line)
    "ours": ("symremesh", "#d62728", "o", "-"),
    "ours-plain": ("symremesh --no-symmetry", "#ff9896", "o", "-"),
    "cgal-lt": ("CGAL Lindstrom-Turk", "#1f77b4", "s", "--"),
    "open3d": ("Open3D QEM", "#2ca02c", "^", "--"),
    "meshopt": ("meshoptimizer", "#9467bd", "v", "--"),
    "blender": ("Blender Decimate", "#ff7f0e", "D", "--"),
    "cgal-vsa": ("CGAL VSA", "#7f7f7f", "x", "--"),
}


def main():
    if len(sys.argv) != 3:
        sys.exit("usage: plot_peers.py PEERS.json OUT.png")
    with open(sys.argv[1]) as f:
        doc = json.load(f)
    meshes = [m for m in doc["meshes"] if m.get("budgets")]
    if not meshes:
        sys.exit("plot_peers.py: no results in " + sys.argv[1])
    cols = min(4, len(meshes))
    rows = math.ceil(len(meshes) / cols)
    fig, axes = plt.subplots(rows, cols, figsize=(3.6 * cols, 3.0 * rows), squeeze=False)
    for ax, mesh in zip(axes.flat, meshes):
        for method, (label, colour, marker, line) in STYLE.items():
            points = sorted((r["faces"], r["rmsd"]) for e in mesh["budgets"] for r in e["rows"]
                            if r["method"] == method and r.get("rmsd") and e["budget"] == e["asked"])
            if points:
                ax.plot([p[0] for p in points], [p[1] for p in points], line, color=colour, marker=marker,
                        markersize=4, linewidth=1.2, label=label)
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_title("%s (%d faces)" % (mesh["name"], mesh["input_faces"]), fontsize=9)
        ax.xaxis.set_minor_formatter(matplotlib.ticker.NullFormatter())
        ax.yaxis.set_minor_formatter(matplotlib.ticker.NullFormatter())
        ax.tick_params(which="both", labelsize=7)
        ax.grid(True, which="both", linewidth=0.3, alpha=0.5)
    for ax in list(axes.flat)[len(meshes):]:
        ax.axis("off")
    for ax in axes[:, 0]:
        ax.set_ylabel("RMSD / diagonal", fontsize=8)
    for ax in axes[-1, :]:
        ax.set_xlabel("faces", fontsize=8)
    legend = {}
    for ax in axes.flat:
        for handle, label in zip(*ax.get_legend_handles_labels()):
            legend.setdefault(label, handle)
    labels = [s[0] for s in STYLE.values() if s[0] in legend]
    handles = [legend[label] for label in labels]
    ncol = min(4, len(labels))
    legend_rows = math.ceil(len(labels) / ncol)
    bottom = 0.35 * legend_rows / (3.0 * rows)  # the legend's share of the figure height
    fig.legend(handles, labels, loc="lower center", ncol=ncol, fontsize=8, frameon=False)
    fig.suptitle("RMSD against faces (%s; budgets below the input's faces)" % doc.get("date", ""), fontsize=10)
    fig.tight_layout(rect=(0, bottom, 1, 0.97))
    fig.savefig(sys.argv[2], dpi=110)


if __name__ == "__main__":
    main()
