"""Where the erosion is on the elbow: run with pvpython in the case after Allrun,
    pvpython erosionPeaks.py [pneumaticElbow.foam]
Prints the deepest faces (SIEM and Finnie), the eroded volume of the bend per 10
degrees along it, and the split between its outer and inner wall, at the last time."""
import sys, math
import numpy as np
import os
sys.path[:0] = [os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "lib"),
                os.path.join(os.environ.get("DEMERO_PROJECT", ""), "tutorials", "lib")]
import wallAngles as wa
import pvPatches
names = ['erosionDepthSIEM', 'erosionDepthFinnie', 'wallImpacts', 'erosionVolumeSIEM', 'erosionVolumeFinnie']
t, P, A = pvPatches.faceCentres(sys.argv[1] if len(sys.argv) > 1 else 'pneumaticElbow.foam',
                                ['elbow', 'inletPipe', 'outletPipe'], names)
Rb = wa.ELBOW_BEND_RADIUS
rows = [(P[i],) + tuple(A[n][i] for n in names) for i in range(len(P))]
def where(p):
    x, y, z = p
    if x < 0: return "inlet pipe, %.0f mm before the bend" % (-x*1000)
    if z > Rb: return "outlet pipe, %.0f mm after the bend" % ((z-Rb)*1000)
    theta = wa.bendAngle(x, z)
    rr = math.hypot(x, Rb - z)
    side = "outer" if wa.onExtrados(x, z) else "inner"
    return "bend at %.0f deg, %s wall (r = %.1f mm from the bend centre line %.1f)" % (theta, side, rr*1000, Rb*1000)
for k, name in [(1, "SIEM depth"), (2, "Finnie depth")]:
    m = max(rows, key=lambda q: q[k])
    print("peak %s %.3e m at (%.4f %.4f %.4f): %s" % (name, m[k], m[0][0], m[0][1], m[0][2], where(m[0])))
# angular distribution of SIEM volume on the bend
bins = np.zeros(9); binsF = np.zeros(9)
for q in rows:
    x, y, z = q[0]
    if x >= 0 and z <= Rb:
        th = wa.bendAngle(x, z); k = min(8, int(th // 10))
        bins[k] += q[4]; binsF[k] += q[5]
print("bend volume per 10 deg: SIEM", " ".join("%.2e" % v for v in bins))
print("bend volume per 10 deg: Finnie", " ".join("%.2e" % v for v in binsF))
print("total SIEM %.3e Finnie %.3e" % (sum(q[4] for q in rows), sum(q[5] for q in rows)))
top = sorted(rows, key=lambda q: -q[1])[:8]
for q in top:
    print("  SIEM depth %.3e Finnie %.3e impacts %3d  %s" % (q[1], q[2], q[3], where(q[0])))
outer = [q for q in rows if q[0][0] >= 0 and q[0][2] <= Rb and wa.onExtrados(q[0][0], q[0][2])]
m = max(outer, key=lambda q: q[1])
print("outer-wall peak SIEM depth %.3e: %s" % (m[1], where(m[0])))
inner = [q for q in rows if q[0][0] >= 0 and q[0][2] <= Rb and math.hypot(q[0][0], Rb - q[0][2]) < Rb]
print("bend outer wall: SIEM volume %.3e, inner wall %.3e" % (sum(q[4] for q in outer), sum(q[4] for q in inner)))
