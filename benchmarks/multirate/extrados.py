"""The extrados profile of the elbow: run with pvpython,
    pvpython extrados.py CASE.foam
Prints one line 'extrados SIEM|Finnie v0 v1 ... v8': the eroded volume [m3] on
the outer half of the bend's wall (farther from the bend's centre than its
centre line) in nine bins of 10 degrees of bend angle, at the last time."""
import sys, math
from paraview.simple import OpenFOAMReader, CellCenters
from paraview import servermanager
from vtk.numpy_interface import dataset_adapter as dsa
import numpy as np
import os
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tutorials", "lib"))
import wallAngles as wa

r = OpenFOAMReader(FileName=sys.argv[1])
r.MeshRegions = ['patch/elbow']
r.CellArrays = ['erosionVolumeSIEM', 'erosionVolumeFinnie']
r.UpdatePipelineInformation()
t = r.TimestepValues[-1]
r.UpdatePipeline(t)
cc = CellCenters(Input=r)
cc.UpdatePipeline(t)
d = servermanager.Fetch(cc)
it = d.NewIterator()
it.InitTraversal()
bins = {"SIEM": np.zeros(9), "Finnie": np.zeros(9)}
while not it.IsDoneWithTraversal():
    b = dsa.WrapDataObject(it.GetCurrentDataObject())
    P = np.array(b.Points)
    for name in bins:
        v = b.PointData['erosionVolume' + name]
        if v is None or isinstance(v, dsa.VTKNoneArray):
            continue
        v = np.array(v)
        for i in range(len(P)):
            x, y, z = P[i]
            theta = wa.bendAngle(x, z)
            if not wa.onExtrados(x, z) or not (0 <= theta < 90):
                continue
            bins[name][int(theta // 10)] += v[i]
    it.GoToNextItem()
for name, v in bins.items():
    print("extrados %s %s" % (name, " ".join("%.6e" % x for x in v)))
