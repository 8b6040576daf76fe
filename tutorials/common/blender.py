# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright froth authors
# froth: the foam surfaces in Blender.  Imports a PLY frame written by froth
# (surfaces { write yes; format (ply); }) as one mesh that keeps the
# per-face data Blender's own PLY importer drops (Blender 3.4 keeps the
# vertices and faces only): integer face attributes "bubble", "other" (the
# second bubble of a film, -1 on an outer surface) and "film" (1 film,
# 0 outer surface), and two materials, thin translucent films and fainter
# outer caps, as the paper draws the foam.  Optionally renders it with
# Cycles on the CPU and saves a .blend to open in Blender's interface.
#
# usage: blender -b -P blender.py -- FILE.ply [--render OUT.png] [--size W H]
#                                   [--samples N] [--save FILE.blend]
#   --render OUT.png  a picture: camera from the side and above, one sun,
#                     a dark background
#   --size W H        its size in pixels (default 800 600)
#   --samples N       Cycles samples per pixel (default 32)
#   --save FILE.blend the scene, to open with blender FILE.blend
# As a module (inside Blender): importFrothPly(path) -> the object.
import math
import os
import struct
import sys

import bpy
import numpy as np

FACE_PROPERTIES = ["property list uchar int vertex_indices", "property int bubble",
                   "property int other", "property uchar film"]


def readFrothPly(path):
    """Points (n x 3 float32), the faces' corner counts, their corners, and
    bubble, other, film per face, of a binary little-endian froth PLY."""
    data = open(path, "rb").read()
    end = data.index(b"end_header\n") + len(b"end_header\n")
    header = data[:end].decode().splitlines()
    if header[0] != "ply" or header[1] != "format binary_little_endian 1.0":
        raise ValueError(f"{path}: not a binary little-endian PLY")
    counts = {l.split()[1]: int(l.split()[2]) for l in header if l.startswith("element ")}
    nv, nf = counts.get("vertex", 0), counts.get("face", 0)
    props = header[header.index(f"element face {nf}") + 1:][:4]
    if props != FACE_PROPERTIES:
        raise ValueError(f"{path}: face properties {props} are not froth's")
    points = np.frombuffer(data, dtype="<f4", count=3 * nv, offset=end).reshape(nv, 3)
    sizes = np.empty(nf, dtype=np.int32)
    corners = []
    bubble = np.empty(nf, dtype=np.int32)
    other = np.empty(nf, dtype=np.int32)
    film = np.empty(nf, dtype=np.int32)
    pos = end + 12 * nv
    unpackTail = struct.Struct("<iiB").unpack_from
    for k in range(nf):
        m = data[pos]
        corners.append(np.frombuffer(data, dtype="<i4", count=m, offset=pos + 1))
        pos += 1 + 4 * m
        bubble[k], other[k], film[k] = unpackTail(data, pos)
        sizes[k] = m
        pos += 9
    if pos != len(data):
        raise ValueError(f"{path}: {len(data) - pos} bytes after the faces")
    corners = np.concatenate(corners).astype(np.int32) if corners else np.empty(0, np.int32)
    return points, sizes, corners, bubble, other, film


def material(name, colour, alpha, roughness):
    """A translucent soap-film surface (Principled BSDF; alpha is the part
    that is not seen through)."""
    m = bpy.data.materials.new(name)
    m.use_nodes = True
    m.blend_method = "BLEND"       # Eevee and the viewport: see-through
    m.diffuse_color = (*colour, alpha)
    bsdf = m.node_tree.nodes["Principled BSDF"]
    bsdf.inputs["Base Color"].default_value = (*colour, 1.0)
    bsdf.inputs["Alpha"].default_value = alpha
    bsdf.inputs["Roughness"].default_value = roughness
    bsdf.inputs["Specular"].default_value = 0.8
    return m


def importFrothPly(path, name=None):
    """The foam of one PLY frame as a mesh object with its face attributes
    and materials (0 outer surface, 1 film)."""
    points, sizes, corners, bubble, other, film = readFrothPly(path)
    mesh = bpy.data.meshes.new(name or bpy.path.display_name_from_filepath(path))
    mesh.vertices.add(len(points))
    mesh.vertices.foreach_set("co", points.astype(np.float32).ravel())
    mesh.loops.add(len(corners))
    mesh.loops.foreach_set("vertex_index", corners)
    mesh.polygons.add(len(sizes))
    starts = np.zeros(len(sizes), dtype=np.int32)
    if len(sizes):
        starts[1:] = np.cumsum(sizes)[:-1]
    mesh.polygons.foreach_set("loop_start", starts)
    mesh.polygons.foreach_set("loop_total", sizes)
    mesh.polygons.foreach_set("material_index", film)
    mesh.polygons.foreach_set("use_smooth", (film == 0).astype(np.int32))  # round caps, flat films
    for attr, values in (("bubble", bubble), ("other", other), ("film", film)):
        mesh.attributes.new(attr, "INT", "FACE").data.foreach_set("value", values)
    mesh.update(calc_edges=True)
    mesh.validate(verbose=False)
    mesh.materials.append(material("froth outer surface", (0.75, 0.85, 1.0), 0.12, 0.05))
    mesh.materials.append(material("froth film", (1.0, 0.95, 0.85), 0.3, 0.1))
    obj = bpy.data.objects.new(mesh.name, mesh)
    bpy.context.scene.collection.objects.link(obj)
    return obj


def frame(obj, size, samples):
    """Camera, light and background for a picture of obj with Cycles (CPU)."""
    scene = bpy.context.scene
    pts = np.array([obj.matrix_world @ v.co for v in obj.data.vertices]) if obj.data.vertices else np.zeros((1, 3))
    lo, hi = pts.min(axis=0), pts.max(axis=0)
    centre, extent = (lo + hi) / 2, max(float(np.linalg.norm(hi - lo)), 1e-6)
    cam = bpy.data.objects.new("camera", bpy.data.cameras.new("camera"))
    scene.collection.objects.link(cam)
    side = np.array([1.0, -1.6, 0.9])
    cam.location = centre + 1.4 * extent * side / np.linalg.norm(side)
    d = centre - np.array(cam.location)
    cam.rotation_euler = (math.atan2(math.hypot(d[0], d[1]), -d[2]), 0, math.atan2(d[1], d[0]) - math.pi / 2)
    cam.data.clip_start, cam.data.clip_end = extent * 1e-3, extent * 10
    scene.camera = cam
    sun = bpy.data.objects.new("sun", bpy.data.lights.new("sun", "SUN"))
    sun.data.energy = 3.0
    sun.rotation_euler = (0.6, 0.2, 0.8)
    scene.collection.objects.link(sun)
    world = bpy.data.worlds.new("froth") if scene.world is None else scene.world
    scene.world = world
    world.use_nodes = True
    world.node_tree.nodes["Background"].inputs["Color"].default_value = (0.02, 0.025, 0.04, 1)
    scene.render.engine = "CYCLES"
    scene.cycles.device = "CPU"
    scene.cycles.samples = samples
    scene.cycles.use_denoising = False
    scene.cycles.transparent_max_bounces = 64   # many films behind each other
    scene.render.resolution_x, scene.render.resolution_y = size
    scene.render.resolution_percentage = 100
    scene.render.image_settings.file_format = "PNG"
    scene.render.image_settings.color_mode = "RGB"
    scene.render.image_settings.color_depth = "8"


def main(argv):
    args = argv[argv.index("--") + 1:] if "--" in argv else []
    if not args or args[0].startswith("-"):
        raise SystemExit("usage: blender -b -P blender.py -- FILE.ply [--render OUT.png] [--size W H] "
                         "[--samples N] [--save FILE.blend]")
    path, out, save, size, samples = args[0], None, None, (800, 600), 32
    k = 1
    while k < len(args):
        if args[k] == "--render":
            out = args[k + 1]; k += 2
        elif args[k] == "--save":
            save = args[k + 1]; k += 2
        elif args[k] == "--size":
            size = (int(args[k + 1]), int(args[k + 2])); k += 3
        elif args[k] == "--samples":
            samples = int(args[k + 1]); k += 2
        else:
            raise SystemExit(f"blender.py: unknown option {args[k]}")
    bpy.ops.wm.read_factory_settings(use_empty=True)
    obj = importFrothPly(path)
    film = np.empty(len(obj.data.polygons), dtype=np.int32)
    obj.data.attributes["film"].data.foreach_get("value", film)
    print(f"froth: {path}: {len(obj.data.polygons)} faces ({int(film.sum())} films), "
          f"{len(obj.data.vertices)} points")
    if out:
        frame(obj, size, samples)
        bpy.context.scene.render.filepath = os.path.abspath(out)
        bpy.ops.render.render(write_still=True)
        print(f"froth: rendered {out}")
    if save:
        bpy.ops.wm.save_as_mainfile(filepath=os.path.abspath(save))
        print(f"froth: saved {save}")


if __name__ == "__main__":
    main(sys.argv)
