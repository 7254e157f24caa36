"""Open a case with ParaView's built-in OpenFOAM reader at its last time and check
the wall fields of one patch and the lagrangian cloud.

    pvpython paraviewCloud.py CASE.foam PATCH NPARTICLES FIELD...
The patch's cell (face) fields FIELD... must be there, finite, never negative,
positive on at least one face; the cloud lagrangian/demCloud must have
NPARTICLES points with the arrays U and d. Exit status 0 when all holds.
"""
import math
import sys

from paraview import servermanager
from paraview.simple import OpenFOAMReader

foam, patch, nParticles, fields = sys.argv[1], sys.argv[2], int(sys.argv[3]), sys.argv[4:]
reader = OpenFOAMReader(FileName=foam)
reader.UpdatePipelineInformation()
regions = ["patch/" + patch, "lagrangian/demCloud"]
missing = [r for r in regions if r not in reader.MeshRegions.Available]
if missing:
    print("ParaView: no region %s (available: %s)" % (missing, reader.MeshRegions.Available))
    sys.exit(1)
reader.MeshRegions = regions
reader.CellArrays = fields
reader.LagrangianArrays = ["U", "d"]
times = list(reader.TimestepValues)
if not times:
    print("ParaView found no time in %s" % foam)
    sys.exit(1)
reader.UpdatePipeline(times[-1])
data = servermanager.Fetch(reader)

# The leaves of the multiblock, by name
leaves = {}
def walk(block, name):
    if block is None:
        return
    if block.IsA("vtkMultiBlockDataSet"):
        for i in range(block.GetNumberOfBlocks()):
            walk(block.GetBlock(i), block.GetMetaData(i).Get(block.NAME()))
    else:
        leaves[name] = block
walk(data, "")

status = 0
wall = leaves.get(patch)
if wall is None:
    print("ParaView: patch %s not read (blocks: %s)" % (patch, sorted(leaves)))
    sys.exit(1)
nFaces = wall.GetNumberOfCells()
for name in fields:
    arr = wall.GetCellData().GetArray(name)
    if arr is None:
        print("ParaView: no field %s on patch %s" % (name, patch))
        status = 1
        continue
    vals = [arr.GetValue(i) for i in range(arr.GetNumberOfTuples())]
    nPos = sum(1 for v in vals if v > 0)
    good = (len(vals) == nFaces and all(math.isfinite(v) and v >= 0 for v in vals) and nPos > 0)
    print("ParaView: %s on %s at t = %g: %d values on %d faces, max %g, positive on %d"
          % (name, patch, times[-1], len(vals), nFaces, max(vals) if vals else float("nan"), nPos))
    status = status or (0 if good else 1)

cloud = leaves.get("demCloud")
if cloud is None:
    print("ParaView: cloud demCloud not read (blocks: %s)" % sorted(leaves))
    sys.exit(1)
n = cloud.GetNumberOfPoints()
arrays = [cloud.GetPointData().GetArray(a) for a in ("U", "d")]
print("ParaView: lagrangian/demCloud at t = %g: %d particles (expected %d), arrays U %s, d %s"
      % (times[-1], n, nParticles, "yes" if arrays[0] else "no", "yes" if arrays[1] else "no"))
if n != nParticles or not all(arrays) or any(a.GetNumberOfTuples() != n for a in arrays):
    status = 1
sys.exit(status)
