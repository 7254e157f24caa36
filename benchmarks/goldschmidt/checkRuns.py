#!/usr/bin/env python3
"""Physical checks of the two Goldschmidt runs at the end time: the particles are
all in the column, the bed height, the pressure drop over the bed.
Usage: checkRuns.py <oursCase> <dpmfoamCase> <endTime>
Prints "key: value" lines (the pressures are kinematic, p/rho_gas [m2/s2])."""
import math
import os
import re
import sys

LX, LY, LZ = 0.015, 0.15, 0.45      # column, x in [-LX/2, LX/2], y in [-LY/2, LY/2]
NX, NY, NZ = 2, 30, 90              # blockMesh cells, x fastest
RHO_P, RHO_F, D, G = 2526.0, 1.2, 0.0025, 9.81


def time_dir(case, t):
    """The time folder of case closest to t."""
    best = None
    for n in os.listdir(case):
        try:
            v = float(n)
        except ValueError:
            continue
        if best is None or abs(v - t) < abs(float(best) - t):
            best = n
    return os.path.join(case, best) if best is not None else None


def ascii_list(path):
    """The entries of the first top-level list of an ascii OpenFOAM file."""
    text = open(path).read()
    text = re.sub(r"/\*.*?\*/", "", text, flags=re.S)
    text = re.sub(r"//[^\n]*", "", text)
    m = re.search(r"internalField\s+nonuniform\s+List<scalar>\s*(\d+)\s*\(", text)
    if m:   # a volScalarField
        n = int(m.group(1))
        body = text[m.end():]
        return [float(x) for x in body.split()[:n]]
    m = re.search(r"\n(\d+)\s*\(", text)
    n = int(m.group(1))
    body = text[m.end():]
    pts = re.findall(r"\(\s*([-+0-9.eE]+)\s+([-+0-9.eE]+)\s+([-+0-9.eE]+)\s*\)", body)
    return [tuple(float(c) for c in p) for p in pts[:n]]


def percentile(v, q):
    s = sorted(v)
    return s[min(len(s) - 1, int(q*len(s)))]


def check(name, case, cloud, t):
    td = time_dir(case, t)
    if td is None or not os.path.isdir(td):
        print("%s_result: missing" % name)
        return
    x = ascii_list(os.path.join(td, "lagrangian", cloud, "positions"))
    r = 0.5*D
    inside = sum(1 for (a, b, c) in x
                 if abs(a) <= LX/2 + 1e-9 and abs(b) <= LY/2 + 1e-9 and -1e-9 <= c <= LZ + 1e-9)
    z = [p[2] for p in x]
    print("%s_time: %s" % (name, os.path.basename(td)))
    print("%s_particles: %d (inside the column: %d)" % (name, len(x), inside))
    print("%s_bed_z_mm: mean %.2f, 99%% below %.2f, max %.2f, min %.3f (centres)"
          % (name, 1e3*sum(z)/len(z), 1e3*percentile(z, 0.99), 1e3*max(z), 1e3*min(z)))
    overlapWall = sum(1 for (a, b, c) in x
                      if LX/2 - abs(a) < 0.9*r or LY/2 - abs(b) < 0.9*r or c < 0.9*r)
    print("%s_wall_overlap_over_10pct: %d" % (name, overlapWall))
    p = ascii_list(os.path.join(td, "p"))
    layer = NX*NY
    pb = sum(p[:layer])/layer
    pt = sum(p[-layer:])/layer
    print("%s_dp_kinematic: %.1f (bottom cell layer %.1f, top %.1f)" % (name, pb - pt, pb, pt))
    m = len(x)*RHO_P*math.pi/6*D**3
    print("%s_bed_weight_kinematic: %.1f (buoyant weight / area / rho_gas)"
          % (name, m*(1 - RHO_F/RHO_P)*G/(LX*LY)/RHO_F))


ours, dpm, t = sys.argv[1], sys.argv[2], float(sys.argv[3])
check("ours", ours, "demCloud", t)
if os.path.isfile(os.path.join(dpm, "log.DPMFoam")):
    check("dpmfoam", dpm, "kinematicCloud", t)
