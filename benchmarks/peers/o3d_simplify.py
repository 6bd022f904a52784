#!/usr/bin/env python3
"""Open3D's quadric decimation at a face budget (a peer of benchmarks/peers/).

    o3d_simplify.py IN OUT N

Reads IN with open3d.io.read_triangle_mesh, runs
simplify_quadric_decimation(target_number_of_triangles=N) and writes OUT as OBJ (v/f lines only,
positions at full double precision, unreferenced vertices dropped). Prints one JSON line:
faces, seconds (the decimation call alone), open3d's version. Needs Debian's python3-open3d
(benchmarks/peers/install-peers), i.e. /usr/bin/python3.
"""
import json
import sys
import time

import numpy as np
import open3d as o3d


def write_obj(path, vertices, triangles):
    with open(path, "w") as f:
        for v in vertices:
            f.write("v %r %r %r\n" % (float(v[0]), float(v[1]), float(v[2])))
        for t in triangles:
            f.write("f %d %d %d\n" % (t[0] + 1, t[1] + 1, t[2] + 1))


def main():
    if len(sys.argv) != 4:
        sys.exit("usage: o3d_simplify.py IN OUT N")
    source, target, faces = sys.argv[1], sys.argv[2], int(sys.argv[3])
    o3d.utility.set_verbosity_level(o3d.utility.VerbosityLevel.Error)
    mesh = o3d.io.read_triangle_mesh(source)
    if len(mesh.triangles) == 0:
        sys.exit("o3d_simplify.py: %s: no triangles read" % source)
    start = time.perf_counter()
    out = mesh.simplify_quadric_decimation(target_number_of_triangles=faces)
    seconds = time.perf_counter() - start
    out.remove_unreferenced_vertices()
    triangles = np.asarray(out.triangles)
    write_obj(target, np.asarray(out.vertices), triangles)
    print(json.dumps({"method": "open3d", "input_faces": len(mesh.triangles), "faces": len(triangles),
                      "target_faces": faces, "seconds": seconds, "version": o3d.__version__}))


if __name__ == "__main__":
    main()
