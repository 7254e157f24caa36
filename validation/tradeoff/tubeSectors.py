"""The tube's erosion of tutorials/bubblingBedTube in eight 45 degree sectors from its
bottom, at the last time: run with pvpython,
    pvpython tubeSectors.py CASE.foam
Prints 'sectors SIEM v0 ... v7' and 'sectors Finnie v0 ... v7' [m3]."""
import sys, math
import numpy as np
import os
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tutorials", "lib"))
import wallAngles as wa
import pvPatches

t, P, A = pvPatches.faceCentres(sys.argv[1], ['tube'], ['erosionVolumeSIEM', 'erosionVolumeFinnie'])
bins = {"SIEM": np.zeros(8), "Finnie": np.zeros(8)}
for name in bins:
    v = A['erosionVolume' + name]
    for i in range(len(P)):
        ang = wa.tubeAngle(P[i][0], P[i][2])
        bins[name][int(ang // 45) % 8] += v[i]
for name, v in bins.items():
    print("sectors %s %s" % (name, " ".join("%.6e" % x for x in v)))
