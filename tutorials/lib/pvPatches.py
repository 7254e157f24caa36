"""The wall faces of an OpenFOAM case as pvpython reads them (ParaView's OpenFOAM
reader), for the erosion scripts run with pvpython."""
from paraview.simple import OpenFOAMReader, CellCenters
from paraview import servermanager
from vtk.numpy_interface import dataset_adapter as dsa
import numpy as np


def faceCentres(foamFile, patches, arrays):
    """(t, P, A) at the last written time: the centres P (n x 3) of the faces of
    the patches, in the reader's order, and A[name] (n) of each array; blocks
    without the first array (patches it is not written on) are left out."""
    r = OpenFOAMReader(FileName=foamFile)
    r.MeshRegions = ['patch/' + p for p in patches]
    r.CellArrays = list(arrays)
    r.UpdatePipelineInformation()
    t = r.TimestepValues[-1]
    r.UpdatePipeline(t)
    cc = CellCenters(Input=r)
    cc.UpdatePipeline(t)
    d = servermanager.Fetch(cc)
    it = d.NewIterator()
    it.InitTraversal()
    P, A = [], {a: [] for a in arrays}
    while not it.IsDoneWithTraversal():
        b = dsa.WrapDataObject(it.GetCurrentDataObject())
        first = b.PointData[arrays[0]]
        if first is not None and not isinstance(first, dsa.VTKNoneArray):
            P.append(np.array(b.Points))
            for a in arrays:
                A[a].append(np.array(b.PointData[a]))
        it.GoToNextItem()
    P = np.concatenate(P) if P else np.zeros((0, 3))
    return t, P, {a: (np.concatenate(v) if v else np.zeros(0)) for a, v in A.items()}
