"""Erosion around the tube, in 45 degree sectors from its bottom: run with pvpython
in the case after Allrun,
    pvpython tubeErosion.py [bubblingBedTube.foam]
Prints SIEM and Finnie volumes, their ratio and the impacts per sector at the last time."""
import sys, math
import numpy as np
import os
sys.path[:0] = [os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "lib"),
                os.path.join(os.environ.get("DEMERO_PROJECT", ""), "tutorials", "lib")]
import wallAngles as wa
import pvPatches
t, P, A = pvPatches.faceCentres(sys.argv[1] if len(sys.argv) > 1 else 'bubblingBedTube.foam', ['tube'],
                                ['erosionVolumeSIEM', 'erosionVolumeFinnie', 'wallImpacts', 'shearImpactEnergy'])
S = np.zeros(8); F = np.zeros(8); N = np.zeros(8)
for i in range(len(P)):
    ang = wa.tubeAngle(P[i][0], P[i][2])   # 0 = bottom, 90 = +x side, 180 = top
    k = int(ang // 45) % 8
    S[k] += A['erosionVolumeSIEM'][i]; F[k] += A['erosionVolumeFinnie'][i]; N[k] += A['wallImpacts'][i]
print("t =", t)
for k in range(8):
    print("  %3d-%3d deg from the bottom: SIEM %.3e  Finnie %.3e  ratio %.2f  impacts %d" % (45*k, 45*k+45, S[k], F[k], S[k]/F[k] if F[k] > 0 else float('nan'), N[k]))
print("tube total SIEM %.3e Finnie %.3e ratio %.2f" % (S.sum(), F.sum(), S.sum()/F.sum()))
