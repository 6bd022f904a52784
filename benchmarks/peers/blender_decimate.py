"""Blender's Decimate modifier at a face budget, headless (a peer of benchmarks/peers/).

    blender -b --factory-startup --python blender_decimate.py -- IN OUT N [AXIS]

As REFERENCE.md §6 ran it: an empty scene, bpy.ops.wm.obj_import(forward_axis='Y', up_axis='Z')
(no axis change), a DECIMATE modifier of type COLLAPSE with use_collapse_triangulate, its ratio
corrected (from N / faces, by the evaluated face count) until the count is within 3 % of N or 8
tries are spent, with use_symmetry and symmetry_axis AXIS (X, Y or Z) when given, i.e. where the
plane is an axis plane through the origin; then applied with modifier_apply. OUT is written from
the applied mesh as OBJ with v/f lines only (Blender's own exporter writes o/s/l lines and six
decimals; this writes its float32 positions exactly). Prints one JSON line (the last line of
stdout): faces, seconds (modifier_apply of the final ratio: the decimation itself), the ratio
and the tries.
"""
import json
import sys
import time

import bpy


def main():
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    if len(argv) not in (3, 4):
        sys.exit("usage: blender -b --factory-startup --python blender_decimate.py -- IN OUT N [X|Y|Z]")
    source, target, faces = argv[0], argv[1], int(argv[2])
    axis = argv[3].upper() if len(argv) == 4 else None
    if axis not in (None, "X", "Y", "Z"):
        sys.exit("blender_decimate.py: the axis is X, Y or Z")

    # Phase 1: an empty scene with the input, axes unchanged.
    bpy.ops.wm.read_factory_settings(use_empty=True)
    bpy.ops.wm.obj_import(filepath=source, forward_axis='Y', up_axis='Z')
    objects = [o for o in bpy.context.scene.objects if o.type == 'MESH']
    if len(objects) != 1:
        sys.exit("blender_decimate.py: expected one mesh object, got %d" % len(objects))
    obj = objects[0]
    bpy.context.view_layer.objects.active = obj
    obj.select_set(True)
    input_faces = len(obj.data.polygons)

    # Phase 2: the ratio, corrected by the evaluated face count.
    mod = obj.modifiers.new(name="decimate", type='DECIMATE')
    mod.decimate_type = 'COLLAPSE'
    mod.use_collapse_triangulate = True
    if axis:
        mod.use_symmetry = True
        mod.symmetry_axis = axis
    ratio = min(1.0, faces / max(1, input_faces))
    best = None  # (gap, ratio, count)
    tries = 0
    for tries in range(1, 9):
        mod.ratio = ratio
        depsgraph = bpy.context.evaluated_depsgraph_get()
        depsgraph.update()
        count = len(obj.evaluated_get(depsgraph).data.polygons)
        gap = abs(count - faces) / faces
        if best is None or gap < best[0]:
            best = (gap, ratio, count)
        if gap <= 0.03 or count == 0:
            break
        ratio = min(1.0, ratio * faces / count)
        if ratio == best[1]:
            break
    mod.ratio = best[1]

    # Phase 3: apply (timed) and write.
    start = time.perf_counter()
    bpy.ops.object.modifier_apply(modifier=mod.name)
    seconds = time.perf_counter() - start
    mesh = obj.data
    world = obj.matrix_world
    index = {}
    positions = []
    triangles = []
    for polygon in mesh.polygons:
        vs = list(polygon.vertices)
        for v in vs:
            if v not in index:
                index[v] = len(positions)
                positions.append(world @ mesh.vertices[v].co)
        for k in range(1, len(vs) - 1):  # fan (use_collapse_triangulate gives triangles)
            triangles.append((index[vs[0]], index[vs[k]], index[vs[k + 1]]))
    with open(target, "w") as f:
        for p in positions:
            f.write("v %r %r %r\n" % (p[0], p[1], p[2]))
        for t in triangles:
            f.write("f %d %d %d\n" % (t[0] + 1, t[1] + 1, t[2] + 1))
    print(json.dumps({"method": "blender", "input_faces": input_faces, "faces": len(triangles),
                      "target_faces": faces, "seconds": seconds, "ratio": best[1], "tries": tries,
                      "symmetry_axis": axis, "version": bpy.app.version_string}))
    sys.stdout.flush()


main()
