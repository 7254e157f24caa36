"""Open a case with ParaView's built-in OpenFOAM reader and check the given cell
fields at the last time: present, as many values as cells, finite.

    pvpython paraviewRead.py CASE.foam FIELD...
Exit status 0 when all fields are there and finite.
"""
import math
import sys

from paraview import servermanager
from paraview.simple import OpenFOAMReader

foam, fields = sys.argv[1], sys.argv[2:]
reader = OpenFOAMReader(FileName=foam)
reader.MeshRegions = ["internalMesh"]
reader.CellArrays = fields
reader.UpdatePipelineInformation()
times = list(reader.TimestepValues)
if not times:
    print("ParaView found no time in %s" % foam)
    sys.exit(1)
reader.UpdatePipeline(times[-1])
block = servermanager.Fetch(reader).GetBlock(0)
nCells = block.GetNumberOfCells()
status = 0
for name in fields:
    arr = block.GetCellData().GetArray(name)
    if arr is None:
        print("ParaView: no cell field %s at t = %g" % (name, times[-1]))
        status = 1
        continue
    n = arr.GetNumberOfTuples()
    lo, hi = arr.GetRange(-1) if arr.GetNumberOfComponents() > 1 else arr.GetRange()
    finite = math.isfinite(lo) and math.isfinite(hi)
    print("ParaView: %s at t = %g: %d values on %d cells, range %g .. %g" % (name, times[-1], n, nCells, lo, hi))
    if n != nCells or not finite:
        status = 1
sys.exit(status)
