# Run inside Blender (test_blender.py): blender -b --factory-startup --python-exit-code 1
#   --python blender_addon_check.py -- ADDON.zip
# Installs and enables the add-on zip, checks that its bundled module imports in Blender's Python,
# then drives object.symmetric_remesh on a procedural object (Suzanne, mirror-symmetric in its
# local x = 0, with a modifier and a transform, so the evaluated mesh in world space is what counts).
import sys

import bpy
import numpy as np

ZIP = sys.argv[sys.argv.index("--") + 1]
checks = []


def check(name, condition, detail=""):
    checks.append(name)
    if not condition:
        raise AssertionError("%s failed %s" % (name, detail))
    print("ok:", name, detail)


# The add-on installs from the zip and its bundled module imports.
bpy.ops.preferences.addon_install(filepath=ZIP, overwrite=True)
bpy.ops.preferences.addon_enable(module="symmetric_remesh")
import symmetric_remesh  # noqa: E402
from symmetric_remesh import symremesh  # noqa: E402

check("module imports inside Blender", symremesh.__file__.startswith(bpy.utils.user_resource("SCRIPTS")),
      symremesh.__file__)
bundled = [line.split()[-1] for line in open("/proc/self/maps") if "libfftw3f.so" in line]
check("the bundled libraries load from the add-on", bundled and all(
    p.startswith(bpy.utils.user_resource("SCRIPTS")) for p in bundled), str(sorted(set(bundled))))
check("operator registered", hasattr(bpy.ops.object, "symmetric_remesh") and
      bpy.ops.object.symmetric_remesh.idname() == "OBJECT_OT_symmetric_remesh")
check("panel registered", hasattr(bpy.types, "VIEW3D_PT_symmetric_remesh"))
check("menu entry", symmetric_remesh.menu_entry in bpy.types.VIEW3D_MT_object._dyn_ui_initialize())

# A procedural object: Suzanne, subdivided once by a modifier, rotated, scaled and moved.
for obj in list(bpy.data.objects):
    bpy.data.objects.remove(obj)
bpy.ops.mesh.primitive_monkey_add()
suzanne = bpy.context.active_object
suzanne.modifiers.new("subdivide", "SUBSURF").levels = 1
suzanne.location = (1.0, 2.0, 0.5)
suzanne.rotation_euler = (0.3, 0.0, 0.7)
suzanne.scale = (1.5, 1.5, 1.5)
bpy.context.view_layer.update()
evaluated_faces = sum(len(p.vertices) - 2 for p in suzanne.evaluated_get(bpy.context.evaluated_depsgraph_get()).data.polygons)

m = np.array(suzanne.matrix_world)
world_x = m[:3, :3] @ np.array([1.0, 0.0, 0.0])
world_x /= np.linalg.norm(world_x)
world_d = float(world_x @ m[:3, 3])

# Detect the plane, a face budget, a new object.
result = bpy.ops.object.symmetric_remesh(target="FACES", faces=400, plane="DETECT", symmetry="AUTO", output="NEW")
check("detect: finished", result == {"FINISHED"}, str(result))
new = bpy.context.active_object
check("detect: a new object", new is not suzanne and new.name.startswith(suzanne.name), new.name)
info = new["symremesh"].to_dict()
check("detect: input faces of the evaluated mesh", info["input_faces"] == evaluated_faces,
      "%d vs %d" % (info["input_faces"], evaluated_faces))
check("detect: the face budget", abs(len(new.data.polygons) - 400) <= 10, str(len(new.data.polygons)))
n = np.array(info["plane"][:3])
check("detect: the plane is the object's x = 0 in world space",
      abs(abs(n @ world_x) - 1.0) < 1e-3 and abs(abs(info["plane"][3]) - abs(world_d)) < 2e-2,
      "n=%s d=%.4f expected n=%s d=%.4f" % (n, info["plane"][3], world_x, world_d))
check("detect: symmetric", info["symmetry"] == 1.0, info["symmetry_reason"])
check("detect: report figures", 0.0 < info["rmsd"] < 0.02 and info["seconds"] > 0.0, str(info))
co = np.empty(3 * len(new.data.vertices))
new.data.vertices.foreach_get("co", co)
co = co.reshape(-1, 3)
mirrored = co - 2.0 * (co @ n - info["plane"][3])[:, None] * n
gap = np.min(np.linalg.norm(mirrored[:, None, :] - co[None, :, :], axis=2), axis=1)
check("detect: the result is mirror-symmetric in world space", np.max(gap) < 1e-4, "max gap %.2e" % np.max(gap))
check("detect: identity transform (world space)", np.allclose(np.array(new.matrix_world), np.eye(4)))

# The panel's text.
lines = symmetric_remesh.panel_lines(info)
check("panel: plane and figures", lines[0].startswith("Plane (detect)") and any("RMSD" in l for l in lines), str(lines))

# The object's own X plane, proxies, replacing the mesh (the modifier applied).
bpy.context.view_layer.objects.active = suzanne
result = bpy.ops.object.symmetric_remesh(target="PROXIES", proxies=60, plane="X", output="REPLACE")
check("object X: finished", result == {"FINISHED"}, str(result))
info = suzanne["symremesh"].to_dict()
check("object X: replaced in place", bpy.context.active_object is suzanne and len(suzanne.modifiers) == 0)
check("object X: the given plane", info["plane_source"] == "given" and
      abs(abs(np.array(info["plane"][:3]) @ world_x) - 1.0) < 1e-9, str(info["plane"]))
check("object X: fewer faces", len(suzanne.data.polygons) < evaluated_faces, str(len(suzanne.data.polygons)))

# Symmetry off on a plain cube; a non-mesh object cannot run it.
bpy.ops.mesh.primitive_cube_add()
result = bpy.ops.object.symmetric_remesh(target="PROXIES", proxies=6, symmetry="OFF", plane="Y")
check("cube, symmetry off: finished", result == {"FINISHED"})
check("cube, symmetry off: plain", bpy.context.active_object["symremesh"]["symmetry"] == 0.0)
# A mesh without faces: refused, nothing changed.
points = bpy.data.meshes.new("points")
points.from_pydata([(0.0, 0.0, 0.0), (1.0, 0.0, 0.0), (0.0, 1.0, 0.0)], [], [])
cloud = bpy.data.objects.new("points", points)
bpy.context.scene.collection.objects.link(cloud)
bpy.context.view_layer.objects.active = cloud
objects = len(bpy.data.objects)
try:
    result = str(bpy.ops.object.symmetric_remesh())
except RuntimeError as e:  # an operator's error report raises in a script
    result = str(e)
check("no faces: refused with the module's message", "faces: expected a non-empty integer array" in result, result)
check("no faces: nothing changed", len(bpy.data.objects) == objects and cloud.data is points and "symremesh" not in cloud)
bpy.ops.object.empty_add()
try:
    bpy.ops.object.symmetric_remesh()
    polled = True
except RuntimeError:
    polled = False
check("an empty cannot run it", not polled)

print("blender add-on checks: %d passed, 0 failed" % len(checks))
