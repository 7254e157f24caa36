"""The figures of validation/tradeoff: python3 analyse.py RUN tradeoff.csv pareto.png seed...

Per scene (run/elbow, run/bed): the reference is the mean over its seeds (ref_s<seed>);
its noise is the spread of single runs over the seeds. A run is inside the noise when
every key quantity q lies within the 95 % prediction interval of one more reference
run, |q - mean| <= t s sqrt(1 + 1/n) (s the standard deviation over the n seeds, t
Student's 97.5 % quantile with n - 1 degrees of freedom): the error in noise units is
z = |q - mean| / (t s sqrt(1 + 1/n)), inside for z <= 1. A profile (the elbow's
extrados in 10-degree bins, the tube's 45-degree sectors) counts by its L1 distance
from the reference's, sum |p - p_ref| / sum p_ref, against the same interval of the
seeds' own distances from the mean of the others; the elbow's peak bin must be within
one bin of a seed's. The relative errors |q - mean|/mean are in the CSV too."""
import csv
import math
import re
import statistics
import sys

run, csvPath, pngPath = sys.argv[1], sys.argv[2], sys.argv[3]
seeds = sys.argv[4:]

KEYS = {
    "elbow": ["elbow_SIEM", "elbow_Finnie", "elbow_impacts",
              "outletPipe_SIEM", "outletPipe_Finnie", "outletPipe_impacts"],
    "bed": ["tube_SIEM", "tube_Finnie", "tube_impacts",
            "walls_SIEM", "inlet_SIEM"],
}
PROFILE = {"elbow": "extrados", "bed": "sectors"}


def readRuns(scene):
    out = []
    for line in open("%s/%s/runs.txt" % (run, scene)):
        w = line.split()
        if len(w) < 5:
            continue
        out.append({"case": w[0], "knob": w[1], "setting": " ".join(w[2:-2]),
                    "wall": float(w[-2]), "status": w[-1]})
    return out


def readCase(scene, case):
    d = "%s/%s/%s" % (run, scene, case)
    log = open(d + "/log.demErosionFoam").read()
    s = log[log.rfind("demCloud summary"):]
    q = {}
    m = re.search(r"particle-steps\s+(\S+) in (\S+) s", s)
    if m:
        q["particle_steps"], q["cloud_s"] = float(m.group(1)), float(m.group(2))
    for name, siem, finnie, imp in re.findall(
            r"^    (\w+): shear impact energy \S+ J, erosion volume SIEM (\S+) m3, Finnie (\S+) m3,"
            r" impacts (\d+)", s, re.M):
        q[name + "_SIEM"], q[name + "_Finnie"], q[name + "_impacts"] = float(siem), float(finnie), float(imp)
    prof = {}
    try:
        for line in open(d + "/profile.txt"):
            w = line.split()
            if w and w[0] == PROFILE[scene]:
                prof[w[1]] = [float(x) for x in w[2:]]
    except OSError:
        pass
    return q, prof


# Student's t, 97.5 % quantile, by degrees of freedom
T975 = {1: 12.706, 2: 4.303, 3: 3.182, 4: 2.776, 5: 2.571, 6: 2.447, 7: 2.365, 8: 2.306, 9: 2.262}


def bound(n):
    """The 95 % prediction half-width of one more run, in units of the seeds' sd"""
    return T975.get(n - 1, 2.0)*math.sqrt(1 + 1.0/n)


def l1(p, ref):
    return sum(abs(a - b) for a, b in zip(p, ref))/sum(ref) if sum(ref) > 0 else math.inf


rows, panels = [], {}
for scene in ("elbow", "bed"):
    try:
        runs = readRuns(scene)
    except OSError:
        continue
    refs = [r for r in runs if r["knob"] == "reference" and r["status"] == "ok"]
    if len(refs) < 2:
        print("%s: fewer than two reference seeds done, skipped" % scene)
        continue
    data = {r["case"]: readCase(scene, r["case"]) for r in runs if r["status"] == "ok"}
    keys = [k for k in KEYS[scene] if all(k in data[r["case"]][0] for r in refs)]
    mean = {k: statistics.mean(data[r["case"]][0][k] for r in refs) for k in keys}
    sd = {k: statistics.stdev(data[r["case"]][0][k] for r in refs) for k in keys}
    refWall = statistics.mean(r["wall"] for r in refs)
    refProf = [statistics.mean(v) for v in zip(*[data[r["case"]][1]["SIEM"] for r in refs])]
    # the profile's noise unit: twice the largest L1 distance of a seed from the others' mean
    loo = []
    for r in refs:
        others = [data[o["case"]][1]["SIEM"] for o in refs if o is not r]
        loo.append(l1(data[r["case"]][1]["SIEM"], [statistics.mean(v) for v in zip(*others)]))
    nRef = len(refs)
    profUnit = statistics.mean(loo) + bound(nRef)*statistics.stdev(loo)
    refPeak = [max(range(len(data[r["case"]][1]["SIEM"])), key=lambda i: data[r["case"]][1]["SIEM"][i]) for r in refs]
    print("== %s: reference over %d seeds, wall %.1f s (seeds: %s)" % (scene, len(refs), refWall,
          " ".join("%.1f" % r["wall"] for r in refs)))
    for k in keys:
        print("   %-22s %12.4g  sd %10.4g (%5.1f %%)" % (k, mean[k], sd[k], 100*sd[k]/mean[k]))
    print("   SIEM profile L1 of a seed from the others: %s (bound %.3f); peak bins %s;"
          " prediction bound %.2f sd" % (" ".join("%.3f" % x for x in loo), profUnit, refPeak, bound(nRef)))
    # the noise, as a row: the seeds' standard deviation of every key quantity
    # and the prediction bound in its units
    noiseRow = {"scene": scene, "case": "reference_sd", "knob": "noise",
                "setting": "%d seeds, bound %.3f sd" % (nRef, bound(nRef)), "status": "ok",
                "wall_s": "%.2f" % refWall}
    for k in keys:
        noiseRow[k] = "%.6g" % sd[k]
    noiseRow["profile_L1"] = "%.4f" % profUnit
    rows.append(noiseRow)
    pts = []
    for r in runs:
        row = {"scene": scene, "case": r["case"], "knob": r["knob"], "setting": r["setting"],
               "wall_s": "%.2f" % r["wall"], "status": r["status"],
               "speedup_vs_reference": "%.3f" % (refWall/r["wall"]) if r["wall"] > 0 else ""}
        if r["status"] != "ok":
            rows.append(row)
            print("   %-18s %-22s failed (%s)" % (r["case"], r["setting"], r["status"]))
            continue
        q, prof = data[r["case"]]
        worstZ, worstK = 0.0, ""
        for k in keys:
            rel = abs(q[k] - mean[k])/mean[k]
            z = abs(q[k] - mean[k])/(bound(nRef)*sd[k]) if sd[k] > 0 else math.inf
            row[k] = "%.6g" % q[k]
            row[k + "_relerr"] = "%.4f" % rel
            row[k + "_z"] = "%.3f" % z
            if z > worstZ:
                worstZ, worstK = z, k
        pl1 = l1(prof["SIEM"], refProf)
        pz = pl1/profUnit if profUnit > 0 else math.inf
        row["profile_L1"] = "%.4f" % pl1
        row["profile_z"] = "%.3f" % pz
        if pz > worstZ:
            worstZ, worstK = pz, "profile"
        if scene == "elbow":
            pk = max(range(len(prof["SIEM"])), key=lambda i: prof["SIEM"][i])
            row["peak_deg"] = "%d-%d" % (10*pk, 10*pk + 10)
            dz = min(abs(pk - p) for p in refPeak)
            row["peak_bins_off"] = str(dz)
            if dz > 1 and 1.5 > worstZ:
                worstZ, worstK = 1.5, "peak"
        row["particle_steps"] = "%.4g" % q.get("particle_steps", 0)
        row["worst_z"] = "%.3f" % worstZ
        row["worst"] = worstK
        row["inside_noise"] = "yes" if worstZ <= 1 else "no"
        maxRel = max(float(row[k + "_relerr"]) for k in keys)
        row["max_relerr"] = "%.4f" % maxRel
        rows.append(row)
        pts.append((r, worstZ, maxRel))
        print("   %-18s %-22s %8.1f s  x%6.2f  worst z %6.2f (%s)  max rel %5.1f %%  L1 %.3f  %s"
              % (r["case"], r["setting"], r["wall"], refWall/r["wall"], worstZ, worstK, 100*maxRel, pl1,
                 row["inside_noise"]))
    panels[scene] = (pts, refWall)

fields = []
for r in rows:
    for k in r:
        if k not in fields:
            fields.append(k)
with open(csvPath, "w", newline="") as fh:
    w = csv.DictWriter(fh, fieldnames=fields)
    w.writeheader()
    for r in rows:
        w.writerow(r)
print("wrote %s (%d runs)" % (csvPath, len(rows)))

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

fig, axes = plt.subplots(1, max(len(panels), 1), figsize=(9*max(len(panels), 1), 6), squeeze=False)
titles = {"elbow": "dilute elbow (tutorials/pneumaticElbow)", "bed": "bubbling bed (tutorials/bubblingBedTube)"}
for ax, (scene, (pts, refWall)) in zip(axes[0], panels.items()):
    knobs = sorted({r["knob"] for r, _, _ in pts})
    cmap = plt.get_cmap("tab10")
    ymax = max([z for _, z, _ in pts] + [2.0])
    ax.axhspan(0, 1, color="0.85", label="inside the noise (95 % prediction interval of a reference run)")
    for i, kn in enumerate(knobs):
        sel = [(r, z) for r, z, _ in pts if r["knob"] == kn]
        ax.scatter([r["wall"] for r, _ in sel], [z for _, z in sel],
                   color="k" if kn == "reference" else cmap(i % 10),
                   marker="*" if kn == "reference" else "osD^vPX<>hp"[i % 11],
                   s=90 if kn == "reference" else 45,
                   label=kn, zorder=3, edgecolors="k", linewidths=0.4)
        for r, z in sel:
            if kn != "reference":
                ax.annotate(r["setting"], (r["wall"], z), textcoords="offset points", xytext=(4, 3),
                            fontsize=7, rotation=30)
    ax.set_xscale("log")
    ax.set_yscale("symlog", linthresh=1)
    ax.set_ylim(0, ymax*1.5)
    ax.set_xlabel("wall time of the run [s] (one core each; see README)")
    ax.set_ylabel("largest error over the key quantities / its noise bound")
    ax.set_title(titles.get(scene, scene))
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0))
fig.tight_layout()
fig.savefig(pngPath, dpi=110)
print("wrote %s" % pngPath)
