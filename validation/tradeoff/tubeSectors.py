"""The tube's erosion of tutorials/bubblingBedTube in eight 45 degree sectors from its
bottom, at the last time: run with pvpython,
    pvpython tubeSectors.py CASE.foam
Prints 'sectors SIEM v0 ... v7' and 'sectors Finnie v0 ... v7' [m3]."""
import sys, math
from paraview.simple import OpenFOAMReader, CellCenters
from paraview import servermanager
from vtk.numpy_interface import dataset_adapter as dsa
import numpy as np
import os
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tutorials", "lib"))
import wallAngles as wa

r = OpenFOAMReader(FileName=sys.argv[1])
r.MeshRegions = ['patch/tube']
r.CellArrays = ['erosionVolumeSIEM', 'erosionVolumeFinnie']
r.UpdatePipelineInformation()
t = r.TimestepValues[-1]
r.UpdatePipeline(t)
cc = CellCenters(Input=r)
cc.UpdatePipeline(t)
d = servermanager.Fetch(cc)
it = d.NewIterator()
it.InitTraversal()
bins = {"SIEM": np.zeros(8), "Finnie": np.zeros(8)}
while not it.IsDoneWithTraversal():
    b = dsa.WrapDataObject(it.GetCurrentDataObject())
    P = np.array(b.Points)
    for name in bins:
        v = b.PointData['erosionVolume' + name]
        if v is None or isinstance(v, dsa.VTKNoneArray):
            continue
        v = np.array(v)
        for i in range(len(P)):
            ang = wa.tubeAngle(P[i][0], P[i][2])
            bins[name][int(ang // 45) % 8] += v[i]
    it.GoToNextItem()
for name, v in bins.items():
    print("sectors %s %s" % (name, " ".join("%.6e" % x for x in v)))
