# Blender add-on "Symmetric Remesh" (docs/blender.md): Object > Symmetric Remesh simplifies the
# evaluated mesh of the active object in world space with symremesh and writes the result as a new
# object or into the object. The zip that `make blender-addon` writes bundles the compiled module
# (symremesh/ beside this file), so the add-on needs nothing else installed.
import threading
import time

import bpy
import numpy as np
from bpy.props import EnumProperty, IntProperty

try:
    from . import symremesh  # the bundled module (the zip)
except ImportError:
    import symremesh  # an installed one (cmake --install, a development tree)

bl_info = {
    "name": "Symmetric Remesh",
    "author": "symremesh",
    "version": (0, 1, 0),
    "blender": (3, 4, 0),
    "location": "Object > Symmetric Remesh; View3D > Sidebar > Symremesh",
    "description": "Symmetry-aware low-poly remeshing (symmetric Variational Shape Approximation)",
    "category": "Object",
}

# What an object made or changed by the operator carries, for the panel (ID properties).
RESULT_KEY = "symremesh"


def world_arrays(obj, depsgraph):
    """(vertices (n, 3) float64 in world space, triangles (m, 3) int32) of the evaluated mesh."""
    evaluated = obj.evaluated_get(depsgraph)
    mesh = evaluated.to_mesh()
    try:
        mesh.calc_loop_triangles()
        co = np.empty(len(mesh.vertices) * 3, dtype=np.float64)
        mesh.vertices.foreach_get("co", co)
        tris = np.empty(len(mesh.loop_triangles) * 3, dtype=np.int32)
        mesh.loop_triangles.foreach_get("vertices", tris)
    finally:
        evaluated.to_mesh_clear()
    m = np.array(obj.matrix_world, dtype=np.float64)
    v = co.reshape(-1, 3) @ m[:3, :3].T + m[:3, 3]
    return v, tris.reshape(-1, 3)


def object_plane(obj, axis):
    """The object's local plane axis = 0 (through its origin) in world space, as (nx, ny, nz, d)."""
    m = np.array(obj.matrix_world, dtype=np.float64)
    local = np.zeros(3)
    local[{"X": 0, "Y": 1, "Z": 2}[axis]] = 1.0
    normal = np.linalg.inv(m[:3, :3]).T @ local  # normals transform by the inverse transpose
    normal /= np.linalg.norm(normal)
    return (*normal, float(normal @ m[:3, 3]))


def mesh_from_arrays(name, vertices, faces):
    """A new mesh datablock with these triangles."""
    me = bpy.data.meshes.new(name)
    me.vertices.add(len(vertices))
    me.vertices.foreach_set("co", np.ascontiguousarray(vertices, dtype=np.float32).ravel())
    me.loops.add(3 * len(faces))
    me.loops.foreach_set("vertex_index", faces.ravel())
    me.polygons.add(len(faces))
    me.polygons.foreach_set("loop_start", np.arange(0, 3 * len(faces), 3, dtype=np.int32))
    me.polygons.foreach_set("loop_total", np.full(len(faces), 3, dtype=np.int32))
    me.update(calc_edges=True)
    me.validate()
    return me


def figures(result, input_faces, seconds):
    """The report's figures the panel shows (flat, for an ID property)."""
    report = result.report
    out = {"input_faces": input_faces, "faces": len(result.faces), "vertices": len(result.vertices),
           "seconds": round(seconds, 2), "plane_source": report["plane_source"],
           "symmetry": report["remesh"]["symmetry"]["amount"],
           "symmetry_reason": report["remesh"]["symmetry"]["reason"],
           "proxies": report["remesh"]["proxies"]}
    evaluation = report.get("evaluate", {})
    if "rmsd" in evaluation:
        out["rmsd"] = evaluation["rmsd"]
        out["hausdorff"] = evaluation["hausdorff"]
    if result.planes:
        p = result.planes[0]
        out["plane"] = [*p.normal, p.offset]
        out["plane_support"] = p.support
    return out


class OBJECT_OT_symmetric_remesh(bpy.types.Operator):
    """Simplify the active mesh with symmetry-aware remeshing (symremesh)"""

    bl_idname = "object.symmetric_remesh"
    bl_label = "Symmetric Remesh"
    bl_options = {"REGISTER", "UNDO"}

    target: EnumProperty(name="Size", items=[("FACES", "Face budget", "The output has this many faces"),
                                             ("PROXIES", "Proxies", "This many planar regions")],
                         default="FACES")
    faces: IntProperty(name="Faces", default=1000, min=4, soft_max=100000)
    proxies: IntProperty(name="Proxies", default=200, min=1, soft_max=10000)
    symmetry: EnumProperty(name="Symmetry", items=[("AUTO", "Auto", "Symmetric where the plane supports most of the surface"),
                                                   ("OFF", "Off", "Plain VSA")], default="AUTO")
    plane: EnumProperty(name="Plane", items=[("DETECT", "Detect", "Detect the mirror plane"),
                                             ("X", "Object X", "The object's local plane x = 0"),
                                             ("Y", "Object Y", "The object's local plane y = 0"),
                                             ("Z", "Object Z", "The object's local plane z = 0")],
                        default="DETECT")
    output: EnumProperty(name="Output", items=[("NEW", "New object", "Add the result as a new object"),
                                               ("REPLACE", "Replace", "Replace the object's mesh (its modifiers are applied)")],
                         default="NEW")

    @classmethod
    def poll(cls, context):
        obj = context.active_object
        return obj is not None and obj.type == "MESH"

    def execute(self, context):
        obj = context.active_object
        start = time.perf_counter()
        vertices, faces = world_arrays(obj, context.evaluated_depsgraph_get())
        planes = "detect" if self.plane == "DETECT" else [object_plane(obj, self.plane)]
        size = {"faces": self.faces} if self.target == "FACES" else {"proxies": self.proxies}
        wm = context.window_manager

        def progress(stage, fraction):
            if threading.current_thread() is threading.main_thread():  # Blender's API is not thread-safe
                wm.progress_update(fraction)

        wm.progress_begin(0.0, 1.0)
        try:
            result = symremesh.remesh(vertices, faces, planes, symmetry=self.symmetry.lower(), progress=progress,
                                      **size)
        except (ValueError, symremesh.Error) as e:
            self.report({"ERROR"}, "Symmetric Remesh: %s" % e)
            return {"CANCELLED"}
        finally:
            wm.progress_end()
        info = figures(result, len(faces), time.perf_counter() - start)

        if self.output == "NEW":
            me = mesh_from_arrays(obj.name + "_symremesh", result.vertices, result.faces)
            target = bpy.data.objects.new(obj.name + "_symremesh", me)  # world space: identity transform
            for collection in obj.users_collection:
                collection.objects.link(target)
            obj.select_set(False)
            target.select_set(True)
            context.view_layer.objects.active = target
        else:
            m = np.array(obj.matrix_world, dtype=np.float64)
            inverse = np.linalg.inv(m)
            local = result.vertices @ inverse[:3, :3].T + inverse[:3, 3]
            old = obj.data
            obj.data = mesh_from_arrays(old.name, local, result.faces)
            obj.modifiers.clear()  # already applied: the result is of the evaluated mesh
            if old.users == 0:
                bpy.data.meshes.remove(old)
            target = obj
        target[RESULT_KEY] = info
        self.report({"INFO"}, "Symmetric Remesh: %d -> %d faces, %s" % (
            len(faces), len(result.faces), info["symmetry_reason"]))
        return {"FINISHED"}


class VIEW3D_PT_symmetric_remesh(bpy.types.Panel):
    """The operator, and the plane and figures of the active object's last result"""

    bl_label = "Symmetric Remesh"
    bl_space_type = "VIEW_3D"
    bl_region_type = "UI"
    bl_category = "Symremesh"

    def draw(self, context):
        layout = self.layout
        layout.operator(OBJECT_OT_symmetric_remesh.bl_idname)
        obj = context.active_object
        info = obj.get(RESULT_KEY) if obj is not None else None
        if not info:
            layout.label(text="No result on the active object")
            return
        for line in panel_lines(info.to_dict() if hasattr(info, "to_dict") else dict(info)):
            layout.label(text=line)


def panel_lines(info):
    """The panel's text for a result's figures."""
    lines = []
    if "plane" in info:
        n = info["plane"]
        lines.append("Plane (%s): n = (%.3f, %.3f, %.3f), d = %.4g" % (info["plane_source"], n[0], n[1], n[2], n[3]))
        if info["plane_source"] == "detect":
            lines.append("Plane support: %.0f %%" % (100.0 * info["plane_support"]))
    else:
        lines.append("Plane: none")
    lines.append("Faces: %d -> %d (%d proxies)" % (info["input_faces"], info["faces"], info["proxies"]))
    if "rmsd" in info:
        lines.append("RMSD: %.3g %% of the diagonal" % (100.0 * info["rmsd"]))
        lines.append("Hausdorff: %.3g %%" % (100.0 * info["hausdorff"]))
    lines.append("Symmetry: %.2f" % info["symmetry"])
    lines.append("Time: %.2f s" % info["seconds"])
    return lines


def menu_entry(self, context):
    self.layout.operator(OBJECT_OT_symmetric_remesh.bl_idname)


CLASSES = (OBJECT_OT_symmetric_remesh, VIEW3D_PT_symmetric_remesh)


def register():
    for cls in CLASSES:
        bpy.utils.register_class(cls)
    bpy.types.VIEW3D_MT_object.append(menu_entry)


def unregister():
    bpy.types.VIEW3D_MT_object.remove(menu_entry)
    for cls in reversed(CLASSES):
        bpy.utils.unregister_class(cls)
