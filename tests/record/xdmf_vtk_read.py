#!/usr/bin/python3
"""Opens a run.xdmf with VTK's XDMF reader, as ParaView does, and prints what
it reads, one "key value..." line each (tests/record/test_xdmf_vtk.cpp checks it):

    /usr/bin/python3 tests/record/xdmf_vtk_read.py RUN.xdmf FRAME

The reader: vtkXdmfReader (ParaView's "XDMF Reader"; its "Xdmf3 Reader",
vtkXdmf3Reader, does not read run.xdmf's hyperslabs: docs/record-format.md).
FRAME: the frame (time step) to read. Exit 77 when the reader's module is not
installed (Debian: package python3-paraview; python3-vtk9 has no XDMF
reader), 1 on any other failure. Values are printed exactly (%.17g).
"""
import math
import sys



def leaves(data):
    """The datasets of a (possibly composite) output"""
    if data.IsA("vtkCompositeDataSet"):
        it = data.NewIterator()
        it.InitTraversal()
        while not it.IsDoneWithTraversal():
            yield it.GetCurrentDataObject()
            it.GoToNextItem()
    else:
        yield data


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    path, frame = sys.argv[1], int(sys.argv[2])
    try:
        from vtkmodules.vtkIOXdmf2 import vtkXdmfReader
        from vtkmodules.vtkCommonExecutionModel import vtkStreamingDemandDrivenPipeline as sddp
    except ImportError as e:
        print("missing vtkmodules.vtkIOXdmf2.vtkXdmfReader (%s)" % e)
        sys.exit(77)

    # Open, list the time steps, read the one asked for
    reader = vtkXdmfReader()
    reader.SetFileName(path)
    reader.UpdateInformation()
    info = reader.GetOutputInformation(0)
    times = list(info.Get(sddp.TIME_STEPS())) if info.Has(sddp.TIME_STEPS()) else []
    print("reader", reader.GetClassName())
    print("timesteps", len(times))
    reader.UpdateTimeStep(times[frame])
    grids = [g for g in leaves(reader.GetOutputDataObject(0)) if g is not None and g.GetNumberOfPoints() > 0]
    if len(grids) != 1:
        print("grids", len(grids))
        sys.exit(1)
    grid = grids[0]

    # Points: count, dimension of the coordinates, the z range of those not NaN
    points = grid.GetPoints()
    n = grid.GetNumberOfPoints()
    print("points", n)
    print("point_components", points.GetData().GetNumberOfComponents())
    z = [points.GetPoint(i)[2] for i in range(n) if not math.isnan(points.GetPoint(i)[0])]
    print("nan_points", n - len(z))
    print("z_range %.17g %.17g" % (min(z), max(z)))
    for i in range(n):
        print("point %d %.17g %.17g %.17g" % ((i,) + points.GetPoint(i)))

    # Fields: pressure (scalar) and velocity (vector) per point, by particle id
    data = grid.GetPointData()
    for field in ("pressure", "velocity"):
        array = data.GetArray(field)
        if array is None:
            print("no_field", field)
            continue
        print("components %s %d" % (field, array.GetNumberOfComponents()))
        for i in range(n):
            print(field, i, " ".join("%.17g" % v for v in array.GetTuple(i)))


if __name__ == "__main__":
    main()
