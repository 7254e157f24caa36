"""The erosion of the bend, as pictures: run with python3 in the case after the
solver and 'postProcess -func writeCellCentres -latestTime' (Allrun does both),
    python3 plotErosionMaps.py [TIME]
Writes, at TIME (the last time written by default),
    pictures/erosionMap.png        the bend's wall unwrapped: the angle around the
                                 pipe (0 at the extrados) against the bend angle,
                                 coloured by the SIEM and the Finnie depth
    pictures/extradosProfile.png   the eroded volume of the extrados (the outer half
                                 of the bend's wall) in 10 degree bins of bend angle,
                                 both models (the profile of validation/tradeoff)
and prints the deepest faces and the profile."""
import os
import sys

# tutorials/lib: beside this tutorial, or in the project of $DEMERO_PROJECT
here = os.path.dirname(os.path.abspath(__file__))
sys.path[:0] = [os.path.join(here, "..", "lib"),
                os.path.join(os.environ.get("DEMERO_PROJECT", ""), "tutorials", "lib")]
import numpy as np
import erosionPlots as ep
import wallAngles as wa

MODELS = ("SIEM", "Finnie")
case = os.getcwd()
time = sys.argv[1] if len(sys.argv) > 1 else ep.latestTime(case)
P = ep.faceCentres(case, time, "elbow")
theta = np.array([wa.bendAngle(x, z) for x, y, z in P])
phi = np.array([wa.aroundAngle(x, y, z) for x, y, z in P])
outer = np.array([wa.onExtrados(x, z) for x, y, z in P])
depth = {m: ep.patchValues(case, time, "erosionDepth" + m, "elbow") for m in MODELS}
volume = {m: ep.patchValues(case, time, "erosionVolume" + m, "elbow") for m in MODELS}

edges = np.arange(0, 91, 10)
profile = {}
for m in MODELS:
    i = np.argmax(depth[m])
    print("t = %s, elbow, deepest %s face %.3e m at bend angle %.1f deg, %.0f deg around"
          " from the extrados" % (time, m, depth[m][i], theta[i], phi[i]))
    profile[m] = np.histogram(theta[outer], bins=edges, weights=volume[m][outer])[0]
    print("extrados %s %s" % (m, " ".join("%.3e" % v for v in profile[m])))

plt = ep.pyplot()
if plt is None:
    sys.exit(0)
import matplotlib.tri as mtri
os.makedirs("pictures", exist_ok=True)

# the map: the faces near the intrados repeated across the +-180 degree seam so
# that the triangulation closes it
seam = np.abs(phi) > 120
tx = np.concatenate([theta, theta[seam]])
ty = np.concatenate([phi, phi[seam] - 360*np.sign(phi[seam])])
tri = mtri.Triangulation(tx, ty)
fig, axes = plt.subplots(1, 2, figsize=(10, 4.6), sharey=True)
for ax, m in zip(axes, MODELS):
    d = 1e12*np.concatenate([depth[m], depth[m][seam]])
    c = ax.tripcolor(tri, d, shading="gouraud", cmap="inferno", vmin=0)
    i = np.argmax(depth[m])
    ax.plot(theta[i], phi[i], "c+", ms=12, mew=2,
            label="deepest %.3g pm" % (1e12*depth[m][i]))
    ax.set_xticks(range(0, 91, 15))
    ax.set_yticks(range(-180, 181, 45))
    ax.set_xlim(theta.min(), theta.max())   # the first and last rings' centres
    ax.set_ylim(-180, 180)
    ax.set_xlabel("bend angle [deg] (0: entry, 90: exit)")
    ax.set_title("%s erosion depth, t = %s s" % (m, time))
    ax.legend(loc="lower right", fontsize=9)
    fig.colorbar(c, ax=ax, label="%s depth [pm]" % m)
axes[0].set_ylabel("angle around the pipe [deg] (0: extrados, +-180: intrados)")
fig.suptitle("pneumaticElbow: the bend's wall unwrapped")
fig.tight_layout()
fig.savefig("pictures/erosionMap.png", dpi=80)
print("wrote pictures/erosionMap.png")

fig, ax = plt.subplots(figsize=(7, 4))
mid = 0.5*(edges[1:] + edges[:-1])
for k, m in enumerate(MODELS):
    ax.bar(mid + (k - 0.5)*4, profile[m], width=4, label=m)
ax.set_xticks(edges)
ax.set_xlim(0, 90)
ax.set_xlabel("bend angle [deg] (0: entry, 90: exit)")
ax.set_ylabel("eroded volume per 10 deg [m$^3$]")
ax.set_title("pneumaticElbow: extrados erosion profile, SIEM and Finnie, t = %s s" % time,
             fontsize=10)
ax.legend()
ax.grid(alpha=0.3, axis="y")
fig.tight_layout()
fig.savefig("pictures/extradosProfile.png", dpi=80)
print("wrote pictures/extradosProfile.png")
