# froth: render the last state of a tutorial with ParaView (pvbatch):
# bubbles as spheres coloured by class (liquid, surface, air), the films if
# written, the alpha = 0.5 surface translucent.  With --surfaces, the foam
# as the paper draws it instead: the foam surfaces (froth's
# surfaces { write yes; }), films and outer caps semi-transparent on a dark
# background.
#
# usage: pvbatch render.py CASE_DIR OUTPUT.png [CLOUD] [--zoom F] [--focus X Y Z]
#                          [--side X Y Z] [--surfaces]
#   --zoom F        move the camera F times closer (default 1: the whole domain)
#   --focus X Y Z   look at this point [m] (default the domain's centre)
#   --side X Y Z    direction from the focus to the camera, made
#                   perpendicular to "up" (default 1 -1.6 0.7)
#   --size W H      picture size in pixels (default 1200 900)
#   --surfaces      draw postProcessing/froth/surfaces/ instead of spheres
import glob
import json
import os
import sys

from paraview.simple import *  # noqa: F401,F403

args, opts, k = [], {}, 1
while k < len(sys.argv):
    a = sys.argv[k]
    if a == "--zoom":
        opts["zoom"] = float(sys.argv[k + 1]); k += 2
    elif a == "--size":
        opts["size"] = [int(sys.argv[k + 1]), int(sys.argv[k + 2])]; k += 3
    elif a == "--surfaces":
        opts["surfaces"] = True; k += 1
    elif a in ("--focus", "--side"):
        opts[a[2:]] = [float(x) for x in sys.argv[k + 1:k + 4]]; k += 4
    else:
        args.append(a); k += 1
case = os.path.abspath(args[0])
out = os.path.abspath(args[1])
cloud = args[2] if len(args) > 2 else "froth"
vtk = os.path.join(case, "postProcessing", "froth", "VTK")

with open(os.path.join(vtk, cloud + ".vtp.series")) as f:
    last = json.load(f)["files"][-1]
last_time = last["time"]

view = CreateView("RenderView")
size = opts.get("size", [1200, 900])
view.ViewSize = size
surfacesMode = opts.get("surfaces", False)
view.Background = [0.06, 0.07, 0.1] if surfacesMode else [1, 1, 1]
view.OrientationAxesVisibility = 0
try:
    view.UseColorPaletteForBackground = 0
except AttributeError:
    pass

# The liquid surface.
open(os.path.join(case, "case.foam"), "a").close()
fluid = OpenFOAMReader(FileName=os.path.join(case, "case.foam"))
fluid.MeshRegions = ["internalMesh"]
fluid.CellArrays = ["alpha.water"]
fluid.UpdatePipeline(last_time)
times = fluid.TimestepValues
t = min(times, key=lambda x: abs(x - last_time)) if times else 0
view.ViewTime = t
points = CellDatatoPointData(Input=fluid)
surface = Contour(Input=points, ContourBy=["POINTS", "alpha.water"], Isosurfaces=[0.5])
sd = Show(surface, view)
sd.ColorArrayName = ["POINTS", ""]
sd.DiffuseColor = [0.35, 0.6, 0.85]
sd.Opacity = 0.35

# A 2D slab (one cell thick: one extent far below the others) is seen face
# on, where its alpha = 0.5 surface is only a line: show the liquid below it
# as a translucent sheet too.
b = fluid.GetDataInformation().GetBounds()
extent = [b[1] - b[0], b[3] - b[2], b[5] - b[4]]
thin = min(range(3), key=lambda k: extent[k])
slab = extent[thin] < 0.1 * max(extent)
if slab:
    liquid = Clip(Input=points, ClipType="Scalar", Scalars=["POINTS", "alpha.water"], Value=0.5)
    try:
        liquid.Invert = 0      # keep alpha >= 0.5
    except AttributeError:
        liquid.InsideOut = 0
    ld = Show(liquid, view)
    ld.ColorArrayName = ["POINTS", ""]
    ld.DiffuseColor = [0.6, 0.8, 0.95]
    ld.Opacity = 0.25
    sd.LineWidth = 2

# The domain outline; of a slab, the outline of its mid-plane (the box's
# front and back edges showed as two offset frames face on).
if slab:
    mid = Slice(Input=fluid)
    mid.SliceType = "Plane"
    mid.SliceType.Origin = [(b[0] + b[1]) / 2, (b[2] + b[3]) / 2, (b[4] + b[5]) / 2]
    mid.SliceType.Normal = [1.0 if k == thin else 0.0 for k in range(3)]
    od = Show(Outline(Input=mid), view)
else:
    od = Show(Outline(Input=fluid), view)
od.ColorArrayName = ["POINTS", ""]
od.DiffuseColor = [0.3, 0.3, 0.3]


def threshold(source, lo, hi):
    """Cells whose film value lies in [lo, hi]."""
    t = Threshold(Input=source, Scalars=["CELLS", "film"])
    try:
        t.LowerThreshold, t.UpperThreshold = lo, hi
    except AttributeError:
        t.ThresholdRange = [lo, hi]
    return t


if surfacesMode:
    # The foam surfaces of the write time nearest the bubbles': outer caps
    # faint, films brighter, both seen through.
    sdir = os.path.join(case, "postProcessing", "froth", "surfaces")
    with open(os.path.join(sdir, "surfaces.vtp.series")) as f:
        entry = min(json.load(f)["files"], key=lambda e: abs(e["time"] - last_time))
    foam = XMLPolyDataReader(FileName=[os.path.join(sdir, entry["name"])])
    for lo, hi, colour, opacity in ((0.0, 0.5, [0.75, 0.85, 1.0], 0.18), (0.5, 1.5, [1.0, 0.95, 0.85], 0.35)):
        fd = Show(threshold(foam, lo, hi), view)
        fd.ColorArrayName = ["POINTS", ""]
        fd.DiffuseColor = colour
        fd.Opacity = opacity
        fd.Specular = 0.6
    try:
        view.UseDepthPeeling = 1
        view.MaximumNumberOfPeels = 8
    except AttributeError:
        pass
    sd.DiffuseColor = [0.25, 0.45, 0.75]
    sd.Opacity = 0.25
    od.DiffuseColor = [0.6, 0.6, 0.6]

# The bubbles: spheres of their radius, coloured by class.
if not surfacesMode:
    bubbles = XMLPolyDataReader(FileName=[os.path.join(vtk, last["name"])])
    glyph = Glyph(Input=bubbles, GlyphType="Sphere")
    glyph.ScaleArray = ["POINTS", "radius"]
    glyph.ScaleFactor = 2.0
    glyph.GlyphMode = "All Points"
    glyph.GlyphType.ThetaResolution = 16
    glyph.GlyphType.PhiResolution = 12
    gd = Show(glyph, view)
    ColorBy(gd, ("POINTS", "type"))
    lut = GetColorTransferFunction("type")
    lut.InterpretValuesAsCategories = 1
    lut.Annotations = ["0", "liquid", "1", "surface", "2", "air"]
    lut.IndexedColors = [0.15, 0.35, 0.8, 0.95, 0.55, 0.1, 0.85, 0.85, 0.85]
    gd.SetScalarBarVisibility(view, True)
    bar = GetScalarBar(lut, view)
    bar.Title = "bubble class"
    bar.ComponentTitle = ""
    bar.TitleColor = [0, 0, 0]
    bar.LabelColor = [0, 0, 0]

    # The films, if written.
    films = os.path.join(vtk, "films_" + last["name"][len(cloud) + 1:])
    if os.path.exists(films):
        fd = Show(XMLPolyDataReader(FileName=[films]), view)
        fd.ColorArrayName = ["POINTS", ""]
        fd.DiffuseColor = [0.9, 0.9, 1.0]
        fd.Opacity = 0.5

# Look from the side and a little above, "up" against gravity (constant/g).
import re  # noqa: E402
up = [0.0, 0.0, 1.0]
try:
    g = re.search(r"value\s*\(([^)]*)\)", open(os.path.join(case, "constant", "g")).read())
    gv = [float(x) for x in g.group(1).split()]
    n = sum(x * x for x in gv) ** 0.5
    if n > 0:
        up = [-x / n for x in gv]
except (OSError, AttributeError, ValueError):
    pass
c = [(b[0] + b[1]) / 2, (b[2] + b[3]) / 2, (b[4] + b[5]) / 2]
d = ((b[1] - b[0]) ** 2 + (b[3] - b[2]) ** 2 + (b[5] - b[4]) ** 2) ** 0.5
# A side direction perpendicular to up, with some of each other axis.
side = opts.get("side", [1.0, -1.6, 0.7])
dot = sum(s_ * u for s_, u in zip(side, up))
side = [s_ - dot * u for s_, u in zip(side, up)]
ns = sum(x * x for x in side) ** 0.5
side = [x / ns for x in side]
c = opts.get("focus", c)
dist = 1.6 * d / opts.get("zoom", 1.0)
view.CameraFocalPoint = c
view.CameraViewUp = up
if slab:
    # Face the slab, straight along its thin axis, with a parallel
    # projection that fits the domain (no ResetCamera: it acted on the
    # camera before these settings reached it and kept the oblique view).
    normal = [1.0 if k == thin else 0.0 for k in range(3)]
    view.CameraPosition = [c[k] + 2 * d * normal[k] for k in range(3)]
    view.CameraParallelProjection = 1
    view.CameraParallelScale = 0.55 * max(extent[k] for k in range(3) if k != thin)
else:
    view.CameraPosition = [c[k] + dist * (side[k] + 0.35 * up[k]) for k in range(3)]
    view.CameraParallelProjection = 0
text = Text(Text="t = %.2f s" % last_time)
td = Show(text, view)
td.Color = [1, 1, 1] if surfacesMode else [0, 0, 0]
td.WindowLocation = "Upper Left Corner"
try:    # smallest file (pictures are committed)
    SaveScreenshot(out, view, ImageResolution=size, CompressionLevel="9")
except (TypeError, AttributeError, ValueError):
    SaveScreenshot(out, view, ImageResolution=size)
try:    # 256 colours, a third of the size of the translucent foams' pictures
    from PIL import Image
    Image.open(out).convert("RGB").quantize(256).save(out, optimize=True)
except ImportError:
    pass
print("rendered", out)
