# Renders docs/images/blender-addon.png headless with Blender itself (docs/blender.md):
#   blender -b --factory-startup --python pipeline/blender/screenshot.py -- ADDON.zip OUT.png
# Suzanne (subdivided twice by a modifier: 15,744 triangles) on the left; the add-on's result at 400 faces on the right,
# flat shaded, with its detected plane drawn as a translucent sheet.
import math
import sys

import bpy
import numpy as np
from mathutils import Vector

zip_path, out = sys.argv[sys.argv.index("--") + 1:][:2]
bpy.ops.preferences.addon_install(filepath=zip_path, overwrite=True)
bpy.ops.preferences.addon_enable(module="symmetric_remesh")
for obj in list(bpy.data.objects):
    bpy.data.objects.remove(obj)

bpy.ops.mesh.primitive_monkey_add(location=(-1.4, 0.0, 0.0))
source = bpy.context.active_object
source.modifiers.new("subdivide", "SUBSURF").levels = 2
bpy.ops.object.shade_smooth()
bpy.ops.object.symmetric_remesh(target="FACES", faces=400, plane="DETECT", output="NEW")
result = bpy.context.active_object
result.location.x += 2.8  # beside the source; the plane moves with it below

plane = result["symremesh"]["plane"]
n = np.array(plane[:3])
bpy.ops.mesh.primitive_plane_add(size=2.2)
sheet = bpy.context.active_object
# The sheet's normal (its local z) onto the plane's normal, through the plane's point nearest the
# origin, moved along with the result.
sheet.rotation_mode = "QUATERNION"
sheet.rotation_quaternion = Vector((0.0, 0.0, 1.0)).rotation_difference(Vector(n))
sheet.location = Vector(n * plane[3]) + Vector((2.8, 0.0, 0.0))


def material(name, rgba, alpha=1.0):
    m = bpy.data.materials.new(name)
    m.use_nodes = True
    bsdf = m.node_tree.nodes["Principled BSDF"]
    bsdf.inputs["Base Color"].default_value = rgba
    bsdf.inputs["Roughness"].default_value = 0.6
    if alpha < 1.0:
        bsdf.inputs["Alpha"].default_value = alpha
        m.blend_method = "BLEND"
    return m


source.data.materials.append(material("source", (0.75, 0.72, 0.68, 1.0)))
result.data.materials.append(material("result", (0.55, 0.70, 0.90, 1.0)))
sheet.data.materials.append(material("plane", (1.0, 0.45, 0.2, 1.0), alpha=0.45))
wire = result.modifiers.new("edges", "WIREFRAME")
wire.thickness = 0.008
wire.use_replace = False
wire.material_offset = 1
result.data.materials.append(material("edges", (0.05, 0.08, 0.15, 1.0)))

scene = bpy.context.scene
# From the front, a little from the right and above, so that the plane shows as a sheet.
bpy.ops.object.camera_add(location=(3.6, -7.0, 2.4))
scene.camera = bpy.context.active_object
scene.camera.data.lens = 45
aim = bpy.data.objects.new("aim", None)
aim.location = (0.3, 0.0, -0.15)
scene.collection.objects.link(aim)
track = scene.camera.constraints.new("TRACK_TO")
track.target = aim
bpy.ops.object.light_add(type="SUN", rotation=(math.radians(45), math.radians(-15), math.radians(-35)))
bpy.context.active_object.data.energy = 2.5
scene.world = bpy.data.worlds.new("world")
scene.world.color = (0.25, 0.26, 0.28)
scene.view_settings.view_transform = "Standard"
scene.render.engine = "CYCLES"
scene.cycles.device = "CPU"
scene.cycles.samples = 40
scene.cycles.use_denoising = False
scene.render.resolution_x, scene.render.resolution_y = 640, 300
scene.render.film_transparent = False
scene.render.image_settings.file_format = "PNG"
scene.render.image_settings.color_mode = "RGB"
scene.render.image_settings.compression = 100
scene.render.filepath = out
bpy.ops.render.render(write_still=True)
print("screenshot: wrote", out)
