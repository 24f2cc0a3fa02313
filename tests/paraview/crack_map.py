"""Opens a run's XDMF sidecar in ParaView as a user would (File > Open: the default reader),
checks what it shows against the run file, and renders the crack map to a PNG.

    pvpython crack_map.py RUN.xdmf RUN.h5 OUT.png

Checks: two time steps, t = 0 (the initial sphere: the crack map) and t = /run@end_time (the
final positions), each with the run's N nodes and F triangles; the cell array "fragment" (fragment id per triangle, -1 where a crack runs
through it) equal to /connectivity/triangle_fragment; the point arrays "node_fragment" and
"mass" equal to /particles/shell/fragment and /particles/shell/mass (sum = M_tot); the
the points of each time at /particles/shell/{initial,final}_position. The picture: t = 0
coloured by fragment, cracks black; it must hold many distinct colours. Exit 0 when all hold.
"""

import os
import sys

import h5py
import numpy as np
from paraview import servermanager
from paraview.simple import (ColorBy, ForceTime, GetActiveViewOrCreate, GetColorTransferFunction, OpenDataFile,
                             Render, SaveScreenshot, Show)
from vtkmodules.numpy_interface import dataset_adapter as dsa
from vtkmodules.vtkIOImage import vtkPNGReader
from vtkmodules.util.numpy_support import vtk_to_numpy


def finish(code):
    """Exits at once: ParaView's teardown under Xvfb can raise an X error (GLXBadContext) that
    would turn a passed check into exit 1."""
    sys.stdout.flush()
    sys.stderr.flush()
    os._exit(code)


def fail(message):
    print(f"crack_map.py: {message}", file=sys.stderr)
    finish(1)


def hue(h):
    """A bright colour of hue h in [0, 1) (HSV with s = 0.75, v = 0.95)."""
    import colorsys

    return colorsys.hsv_to_rgb(h, 0.75, 0.95)


def blocks_of(data):
    """The leaf datasets of a (possibly nested) multiblock or multipiece, in order."""
    if data.IsA("vtkMultiBlockDataSet"):
        return [leaf for i in range(data.GetNumberOfBlocks()) for leaf in blocks_of(data.GetBlock(i))]
    if data.IsA("vtkMultiPieceDataSet"):
        return [leaf for i in range(data.GetNumberOfPieces()) for leaf in blocks_of(data.GetPiece(i))]
    return [data]


def main(xdmf, h5, png):
    with h5py.File(h5, "r") as f:
        triangle_fragment = f["connectivity/triangle_fragment"][()]
        node_fragment = f["particles/shell/fragment"][()]
        node_mass = f["particles/shell/mass"][()]
        final = f["particles/shell/final_position"][()]
        total_mass = f["run"].attrs["total_mass"]
        end_time = f["run"].attrs["end_time"]
        initial = f["particles/shell/initial_position"][()]
    # An absolute name: ParaView 5.11's XDMF reader resolves the HDF5 file against "run.xdmf" as
    # if it were a folder ("run.xdmfrun.h5") when the name has no folder part.
    reader = OpenDataFile(os.path.abspath(xdmf))
    if reader is None:
        fail(f"{xdmf}: ParaView found no reader")
    times = list(reader.TimestepValues)
    if times != [0.0, end_time]:
        fail(f"{xdmf}: time steps {times}, expected [0, {end_time}] (initial, final)")
    for time, positions in [(end_time, final), (0.0, initial)]:
        # ForceTime: Fetch would otherwise update the reader at a time of its own choosing.
        blocks = blocks_of(servermanager.Fetch(ForceTime(Input=reader, ForcedTime=time, IgnorePipelineTime=1)))
        if len(blocks) != 1:
            fail(f"{xdmf}: t = {time}: expected one grid, ParaView shows {len(blocks)}")
        block = blocks[0]
        d = dsa.WrapDataObject(block)
        if block.GetNumberOfPoints() != len(node_mass) or block.GetNumberOfCells() != len(triangle_fragment):
            fail(f"t = {time}: {block.GetNumberOfPoints()} points and {block.GetNumberOfCells()} cells, "
                 f"the run has {len(node_mass)} nodes and {len(triangle_fragment)} triangles")
        for name, array, expected in [("fragment", d.CellData, triangle_fragment),
                                      ("node_fragment", d.PointData, node_fragment), ("mass", d.PointData, node_mass)]:
            if name not in array.keys():
                fail(f"t = {time}: no array '{name}' (arrays: {list(array.keys())})")
            if not np.array_equal(np.asarray(array[name]).ravel(), expected):
                fail(f"t = {time}: array '{name}' differs from the run file")
        if not np.isclose(np.asarray(d.PointData["mass"]).sum(), total_mass, rtol=1e-12):
            fail(f"t = {time}: the node masses do not sum to M_tot = {total_mass}")
        if not np.array_equal(np.asarray(d.Points), positions):
            fail(f"t = {time}: the points are not the run file's positions at that time")

    view = GetActiveViewOrCreate("RenderView")
    view.OrientationAxesVisibility = 0
    view.Background = [1, 1, 1]
    try:
        view.UseColorPaletteForBackground = 0  # ParaView >= 5.10: the palette would override it
    except AttributeError:
        pass
    view.ViewTime = 0.0  # the crack map on the undeformed sphere
    display = Show(reader, view)
    display.SetRepresentationType("Surface")
    ColorBy(display, ("CELLS", "fragment"))
    # Categorical colours: neighbouring fragments get far-apart hues (golden-ratio steps), so
    # each piece stands out; -1 (a crack runs through the triangle) is black.
    lut = GetColorTransferFunction("fragment")
    lut.InterpretValuesAsCategories = 1
    ids = [int(i) for i in np.unique(triangle_fragment)]
    lut.Annotations = [str(v) for i in ids for v in (i, i)]
    lut.IndexedColors = [c for i in ids for c in ((0.0, 0.0, 0.0) if i < 0 else hue((0.618034 * i) % 1.0))]
    display.Ambient = 0.35  # flat enough that the far side of a piece is not lost in shadow
    display.Diffuse = 0.75
    view.ResetCamera()
    view.GetActiveCamera().Dolly(1.6)  # the sphere fills the picture
    Render(view)
    SaveScreenshot(png, view, ImageResolution=[800, 800])

    image = vtkPNGReader()
    image.SetFileName(png)
    image.Update()
    out = image.GetOutput()
    pixels = vtk_to_numpy(out.GetPointData().GetScalars())[:, :3]
    colours = len(np.unique(pixels, axis=0))
    dark = np.mean(pixels.sum(axis=1) < 60)
    print(f"{png}: {out.GetDimensions()[0]} x {out.GetDimensions()[1]} px, {colours} colours, "
          f"{100 * dark:.1f}% crack-black; {len(np.unique(triangle_fragment[triangle_fragment >= 0]))} fragments, "
          f"{np.mean(triangle_fragment < 0) * 100:.1f}% of the triangles cracked")
    if colours < 20:
        fail(f"{png}: only {colours} colours: not a crack map")
    if not 0.001 < dark < 0.9:
        fail(f"{png}: {100 * dark:.1f}% black pixels: the cracks are not drawn")
    return 0


if __name__ == "__main__":
    if len(sys.argv) != 4:
        fail("usage: pvpython crack_map.py RUN.xdmf RUN.h5 OUT.png")
    finish(main(*sys.argv[1:]))
