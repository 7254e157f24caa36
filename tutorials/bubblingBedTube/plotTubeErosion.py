"""The erosion around the tube, as pictures: run with python3 in the case after the
solver and 'postProcess -func writeCellCentres -latestTime' (Allrun does both),
    python3 plotTubeErosion.py [TIME]
Writes pictures/tubeErosion.png: the SIEM and Finnie depth of every tube face against
its angle from the tube's bottom, and its impacts, at TIME (the last time written by
default); prints the eroded volumes per 45 degree sector."""
import os
import sys

# tutorials/lib: beside this tutorial, or in the project of $DEMERO_PROJECT
here = os.path.dirname(os.path.abspath(__file__))
sys.path[:0] = [os.path.join(here, "..", "lib"),
                os.path.join(os.environ.get("DEMERO_PROJECT", ""), "tutorials", "lib")]
import numpy as np
import erosionPlots as ep
import wallAngles as wa

case = os.getcwd()
time = sys.argv[1] if len(sys.argv) > 1 else ep.latestTime(case)
P = ep.faceCentres(case, time, "tube")
ang = np.array([wa.tubeAngle(x, z) for x, y, z in P])
val = {q: ep.patchValues(case, time, q, "tube") for q in
       ("erosionDepthSIEM", "erosionDepthFinnie", "erosionVolumeSIEM",
        "erosionVolumeFinnie", "wallImpacts")}
order = np.argsort(ang)
sector = (ang // 45).astype(int) % 8
for m in ("SIEM", "Finnie"):
    v = np.bincount(sector, weights=val["erosionVolume" + m], minlength=8)
    print("t = %s, tube sectors of 45 deg from the bottom, %s volume [m3]: %s"
          % (time, m, " ".join("%.3e" % x for x in v)))

plt = ep.pyplot()
if plt is None:
    sys.exit(0)
fig, (a, b) = plt.subplots(2, 1, figsize=(7, 6), sharex=True,
                           gridspec_kw={"height_ratios": [2, 1]})
for m, style in (("SIEM", "o-"), ("Finnie", "s--")):
    d = val["erosionDepth" + m]
    a.plot(ang[order], 1e12*d[order], style, ms=4,
           label="%s (deepest %.3g pm at %.0f deg)" % (m, 1e12*d.max(), ang[np.argmax(d)]))
a.set_ylabel("erosion depth [pm]")
a.set_ylim(bottom=0)
a.set_title("bubblingBedTube: SIEM and Finnie erosion around the tube, t = %s s" % time)
a.legend(loc="upper left", fontsize=9)
a.grid(alpha=0.3)
b.bar(ang, val["wallImpacts"], width=360/len(ang)*0.8, color="0.4")
b.set_ylabel("impacts per face")
b.set_xlabel("angle around the tube from its bottom [deg] (90: +x side, 180: top)")
b.set_xticks(range(0, 361, 45))
b.set_xlim(0, 360)
b.grid(alpha=0.3)
fig.tight_layout()
os.makedirs("pictures", exist_ok=True)
fig.savefig("pictures/tubeErosion.png", dpi=90)
print("wrote pictures/tubeErosion.png")
