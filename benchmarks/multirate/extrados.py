"""The extrados profile of the elbow: run with pvpython,
    pvpython extrados.py CASE.foam
Prints one line 'extrados SIEM|Finnie v0 v1 ... v8': the eroded volume [m3] on
the outer half of the bend's wall (farther from the bend's centre than its
centre line) in nine bins of 10 degrees of bend angle, at the last time."""
import sys, math
import numpy as np
import os
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tutorials", "lib"))
import wallAngles as wa
import pvPatches

t, P, A = pvPatches.faceCentres(sys.argv[1], ['elbow'], ['erosionVolumeSIEM', 'erosionVolumeFinnie'])
bins = {"SIEM": np.zeros(9), "Finnie": np.zeros(9)}
for name in bins:
    v = A['erosionVolume' + name]
    for i in range(len(P)):
        x, y, z = P[i]
        theta = wa.bendAngle(x, z)
        if not wa.onExtrados(x, z) or not (0 <= theta < 90):
            continue
        bins[name][int(theta // 10)] += v[i]
for name, v in bins.items():
    print("extrados %s %s" % (name, " ".join("%.6e" % x for x in v)))
