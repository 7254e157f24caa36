#!/usr/bin/env python3
"""Reference values and measurements of solverScenes.sh (the solver-level scenes of
the matrix of extremes, solverScenes.md). Each command reads a finished run and prints
one CSV row: scene,parameter,expected,measured,deviation,verdict,note

    solverScenes.py LIB COMMAND ARGS...     (LIB: tests/cases/lib, for foamRead)

The references are written here from the published formulas, independently of the
solver's code (src/fluidForces).
"""
import math
import os
import sys

sys.path.insert(0, sys.argv[1])
import foamRead as fr  # noqa: E402

G = 9.81


def row(scene, parameter, expected, measured, deviation, verdict, note):
    f = [str(x).replace(",", ";") for x in
         (scene, parameter, expected, measured, deviation, verdict, note)]
    print(",".join(f))


def num(x):
    return "%.6g" % x


def dev(measured, expected):
    return "%+.4f" % ((measured - expected)/expected)


def times(case, need="lagrangian/demCloud/U"):
    out = []
    for t in os.listdir(case):
        try:
            float(t)
        except ValueError:
            continue
        if t != "0" and os.path.isfile(os.path.join(case, t, need)):
            out.append(t)
    return sorted(out, key=float)


# ------------------------------------------------------------------- drag laws
# C_D Re/24 of each law's isolated sphere (alpha_f = 1): K = 3 pi mu d (C_D Re/24)

def cdRe24(law, Re):
    if law in ("SchillerNaumann", "Gidaspow"):
        # Gidaspow at alpha_f > 0.8 is Wen-Yu: Schiller-Naumann times alpha_f^-2.65
        return 1 + 0.15*Re**0.687 if Re < 1000 else 0.44*Re/24
    if law == "DiFelice":
        # Dallavalle's C_D = (0.63 + 4.8/sqrt(Re))^2; alpha_f^(2 - chi) = 1
        return (0.63*math.sqrt(Re) + 4.8)**2/24
    if law == "Beetstra":
        # Beetstra, van der Hoef, Kuipers (2007) at phi = 0:
        # F = 1 + 0.413 Re/24 (1 + 8.4 Re^-0.343)/(1 + Re^-1/2)
        return 1 + 0.413*Re/24*(1 + 8.4*Re**-0.343)/(1 + Re**-0.5)
    raise ValueError(law)


def terminalVelocity(law, d, rhoP, rhoF, mu):
    W = (rhoP - rhoF)*math.pi/6*d**3*G
    lo, hi = 0.0, 10.0
    while hi - lo > 1e-14:
        mid = 0.5*(lo + hi)
        Re = rhoF*mid*d/mu
        K = 3*math.pi*mu*d*cdRe24(law, max(Re, 1e-12))
        lo, hi = (mid, hi) if K*mid < W else (lo, mid)
    return 0.5*(lo + hi)


def settling(case, law, nTimes):
    """(mean settling speed over the last nTimes write times, z, count, v_t, Re_t)"""
    rhoF = 1000.0
    mu = rhoF*1e-5
    vt = terminalVelocity(law, 1e-3, 2500.0, rhoF, mu)
    ts = times(case)
    if len(ts) < nTimes:
        return None, None, len(ts), vt, rhoF*vt*1e-3/mu
    vz, n, z = [], 0, 0
    for t in ts[-nTimes:]:
        U = fr.lagrangian(os.path.join(case, t, "lagrangian/demCloud/U"))
        x = fr.lagrangian(os.path.join(case, t, "lagrangian/demCloud/positions"))
        n = len(U)
        vz.append(-U[0][2])
        z = x[0][2]
    return sum(vz)/len(vz), z, n, vt, rhoF*vt*1e-3/mu


def cmd_settle(scene, parameter, case, law, tol, nTimes, note):
    v, z, n, vt, Re = settling(case, law, int(nTimes))
    tol = float(tol)
    if v is None or n != 1 or not math.isfinite(v):
        row(scene, parameter, num(vt), "none", "-", "FAIL",
            "%s: %s write times with one particle (log: %s/log)" % (note, n, case))
        return
    d = (v - vt)/vt
    ok = abs(d) <= tol and z > 0.5e-3
    row(scene, parameter, num(vt), num(v), "%+.4f" % d, "ok" if ok else "FAIL",
        "%s; v_t [m/s] of the law's isolated sphere at Re_t %.3g; mean of the last %s"
        " write times; tolerance %g" % (note, Re, nTimes, tol))


# ----------------------------------------------------------------- void fraction

def cmd_solidVolume(scene, parameter, case, t, alphaMin, note):
    a = fr.internalField(os.path.join(case, t, "alpha.liquid"))
    V = fr.internalField(os.path.join(case, t, "V"))
    d = fr.lagrangian(os.path.join(case, t, "lagrangian/demCloud/d"))
    U = fr.lagrangian(os.path.join(case, t, "lagrangian/demCloud/U"))
    cells = sum((1 - ai)*Vi for ai, Vi in zip(a, V))
    parts = sum(math.pi/6*di**3 for di in d)
    err = (cells - parts)/parts
    finite = all(math.isfinite(c) for u in U for c in u)
    ok = abs(err) <= 1e-10 and min(a) >= float(alphaMin) and max(a) <= 1 and finite
    row(scene, parameter, num(parts), num(cells), "%+.2e" % err, "ok" if ok else "FAIL",
        "%s; solid volume [m3]: sum of pi/6 d^3 against sum over the cells of"
        " (1 - alpha) V; alpha in [%.6g; %.6g] (alphaMin %s); particle velocity finite;"
        " tolerance 1e-10" % (note, min(a), max(a), alphaMin))


def cmd_alphaCell(scene, parameter, case, t, cell, nP, d, note):
    a = fr.internalField(os.path.join(case, t, "alpha.liquid"))
    V = fr.internalField(os.path.join(case, t, "V"))
    x = fr.lagrangian(os.path.join(case, t, "lagrangian/demCloud/positions"))
    cell, nP, d = int(cell), int(nP), float(d)
    expected = 1 - nP*math.pi/6*d**3/V[cell]
    err = (a[cell] - expected)/expected
    ok = abs(err) <= 1e-12 and len(x) == nP
    row(scene, parameter, "%.12g" % expected, "%.12g" % a[cell], "%+.1e" % err,
        "ok" if ok else "FAIL",
        "%s; alpha of the cell = 1 - N pi/6 d^3/V_cell (analytic); %d particles"
        " written; tolerance 1e-12" % (note, len(x)))


def cmd_stable(scene, parameter, case, nP, fall, note):
    """All particles kept, everything finite, no particle faster than free fall over
    the box and (gasNotFaster) the gas of no cell faster than the fastest particle"""
    ts = times(case)
    nP, fall = int(nP), float(fall)
    vMax, gasMax, ok, worst = 0.0, 0.0, True, ""
    vBound = math.sqrt(2*G*fall)
    for t in ts:
        U = fr.lagrangian(os.path.join(case, t, "lagrangian/demCloud/U"))
        Ug = fr.internalField(os.path.join(case, t, "U"))
        v = max(math.sqrt(sum(c*c for c in u)) for u in U)
        ug = max(math.sqrt(sum(c*c for c in u)) for u in Ug)
        if not (math.isfinite(v) and math.isfinite(ug)) or len(U) != nP:
            ok = False
        vMax = max(vMax, v)
        gasMax = max(gasMax, ug)
    ok = ok and len(ts) > 0 and vMax <= vBound
    row(scene, parameter, "<= %s" % num(vBound), num(vMax), "-", "ok" if ok else "FAIL",
        "%s; fastest particle [m/s] over %d write times against free fall over %g m;"
        " all %d particles kept; fields finite; fastest gas %s m/s"
        % (note, len(ts), fall, nP, num(gasMax)))
    return gasMax, vMax


def cmd_gasNotFaster(scene, parameter, case, note):
    ts = times(case)
    vMax, gMax, tv, tg = 0.0, 0.0, None, None
    for t in ts:
        U = fr.lagrangian(os.path.join(case, t, "lagrangian/demCloud/U"))
        Ug = fr.internalField(os.path.join(case, t, "U"))
        v = max(math.sqrt(sum(c*c for c in u)) for u in U)
        ug = max(math.sqrt(sum(c*c for c in u)) for u in Ug)
        if v > vMax:
            vMax, tv = v, t
        if ug > gMax:
            gMax, tg = ug, t
    ratio = gMax/vMax
    ok = ratio <= 1.05
    row(scene, parameter, "<= 1", "%.4g" % ratio, "-", "ok" if ok else "FAIL",
        "%s; the fastest gas of any cell (%.3g m/s at t = %s s) over the fastest particle"
        " (%.3g m/s at t = %s s); the falling cloud drives the gas of a closed box: the"
        " gas cannot outrun it; tolerance 5 %%" % (note, gMax, tg, vMax, tv))


# ---------------------------------------------------------------- fluidised bed

def bed(case):
    """Voidage of the packed bed (centres below 12 mm), its height, weight per area"""
    pos = []
    with open(os.path.join(case, "constant/particlePositions")) as fh:
        for line in fh:
            line = line.replace("(", " ").replace(")", " ").split()
            if len(line) == 4:
                pos.append([float(v) for v in line])
    A = 12e-3*12e-3
    d = pos[0][3]
    Vp = math.pi/6*d**3
    inside = sum(1 for p in pos if p[2] < 12e-3)
    eps = 1 - inside*Vp/(A*12e-3)
    H = len(pos)*Vp/((1 - eps)*A)
    return pos, d, eps, H, len(pos)*Vp, A


def ergun(dpdx_only, eps, d, rho, mu, Us):
    return (150*mu*(1 - eps)**2*Us/(eps**3*d**2)
            + 1.75*rho*(1 - eps)*Us**2/(eps**3*d))


def cmd_bedUmf(case, rho, mu):
    pos, d, eps, H, Vs, A = bed(case)
    rho, mu = float(rho), float(mu)
    W = Vs*(2500 - rho)*G/A
    lo, hi = 0.0, 10.0
    while hi - lo > 1e-12:
        mid = 0.5*(lo + hi)
        lo, hi = (mid, hi) if ergun(0, eps, d, rho, mu, mid)*H < W else (lo, mid)
    print("%.9g %.6g %.6g %.6g" % (0.5*(lo + hi), eps, H, W))


def inletPressure(case):
    """(t, inlet's area-averaged kinematic p) at every step (surfaceFieldValue)"""
    out = []
    path = os.path.join(case, "postProcessing/inletPressure/0/surfaceFieldValue.dat")
    if not os.path.exists(path):
        return out
    with open(path) as fh:
        for line in fh:
            if line.startswith("#") or not line.strip():
                continue
            t, v = line.split()[:2]
            out.append((float(t), float(v)))
    return out


def particleMomentumZ(case, t, rho_p=2500.0):
    U = fr.lagrangian(os.path.join(case, t, "lagrangian/demCloud/U"))
    d = fr.lagrangian(os.path.join(case, t, "lagrangian/demCloud/d"))
    return sum(rho_p*math.pi/6*di**3*u[2] for u, di in zip(U, d))


def cmd_bedDp(scene, parameter, case, rho, mu, Us, regime, tol, tFrom, note):
    pos, d, eps, H, Vs, A = bed(case)
    rho, mu, Us, tol, tFrom = float(rho), float(mu), float(Us), float(tol), float(tFrom)
    W = Vs*(2500 - rho)*G/A
    L = 0.08   # the column's height
    series = [(t, rho*p - rho*G*L) for t, p in inletPressure(case) if t >= tFrom - 1e-9]
    ts = [t for t in times(case) if float(t) >= tFrom - 1e-9]
    if len(series) < 2 or len(ts) < 2:
        row(scene, parameter, "-", "none", "-", "FAIL", "%s: no pressure series or write"
            " times (log: %s/log)" % (note, case))
        return
    # the mean over the window between the first and the last write time in it
    t1, t2 = float(ts[0]), float(ts[-1])
    dps = [x for t, x in series if t1 + 1e-9 < t <= t2 + 1e-9]
    mean = sum(dps)/len(dps)
    spread = max(dps) - min(dps)
    if regime == "fixed":
        expected = ergun(0, eps, d, rho, mu, Us)*H
        what = "Ergun at the packing's voidage %.4f over its height %.4g m" % (eps, H)
    else:
        # momentum balance of the particles over the window: the pressure drop
        # carries their buoyant weight and the change of their momentum
        dP = particleMomentumZ(case, ts[-1]) - particleMomentumZ(case, ts[0])
        expected = W + dP/((t2 - t1)*A)
        what = ("the bed's buoyant weight per area N V_p (rho_p - rho_f) g/A = %.4g Pa plus"
                " the change of the particles' momentum over the window per area and time"
                " (%+.3g Pa)" % (W, expected - W))
    dv = (mean - expected)/expected
    # the standard error of the mean from blocks of 10 steps: the pressure of
    # a fluidised bed fluctuates, the reference holds for the time mean
    B = 10
    blocks = [sum(dps[i:i + B])/B for i in range(0, len(dps) - B + 1, B)]
    se = (math.sqrt(sum((b - mean)**2 for b in blocks)/(len(blocks) - 1)/len(blocks))
          if len(blocks) > 1 else float("inf"))
    ok = (abs(mean - expected) <= tol*abs(expected) + 2*se
          and all(math.isfinite(x) for x in dps))
    row(scene, parameter, num(expected), num(mean), "%+.4f" % dv, "ok" if ok else "FAIL",
        "%s; bed pressure drop [Pa] rho_f (p_inlet - p_outlet) - rho_f g L; mean of the %d"
        " CFD steps from t = %g to %g s (range %.4g Pa; standard error of the mean %.3g Pa"
        " from blocks of %d steps); reference %s; tolerance %g of it plus 2 standard errors"
        % (note, len(dps), t1, t2, spread, se, B, what, tol))


# ------------------------------------------------------------------- injection

def cmd_release(scene, parameter, case, t, E, nu, overlapRatio, note):
    """Two spheres placed overlapping below the tolerance: their speed after the
    contact against the elastic energy of the overlap (Hertz, no damping)"""
    E, nu, ov = float(E), float(nu), float(overlapRatio)
    r, rho = 0.5e-3, 2500.0
    Es = E/(2*(1 - nu*nu))
    Rs = r/2
    m = rho*math.pi/6*(2*r)**3
    delta = ov*r
    energy = 8.0/15*Es*math.sqrt(Rs)*delta**2.5
    vEach = math.sqrt(2*energy/(m/2))/2
    U = fr.lagrangian(os.path.join(case, t, "lagrangian/demCloud/U"))
    v = max(math.sqrt(sum(c*c for c in u)) for u in U)
    # gravity adds g t to both
    vg = v - G*float(t)
    ok = len(U) == 2 and vg <= vEach*1.01 + 1e-9
    row(scene, parameter, "<= %s" % num(vEach), num(max(vg, 0)), "-", "ok" if ok else "FAIL",
        "%s; relative speed/2 [m/s] of two spheres released from an overlap of %g R (the"
        " Hertz energy 8/15 E* sqrt(R*) delta^2.5; E = %g Pa) less g t; 1 %%"
        % (note, ov, E))


def cmd_patchInjection(scene, parameter, case, nLayer, note):
    ts = times(case)
    nLayer = int(nLayer)
    log = open(os.path.join(case, "log")).read()
    refused = 0
    for line in log.splitlines():
        if line.startswith("demCloud injection:"):
            refused = int(line.split()[2])
    ovl = 0.0
    for line in log.splitlines():
        if "max wall overlap/R" in line:
            ovl = max(ovl, float(line.split("max wall overlap/R")[1].split(",")[0]))
    summ = fr.summary(os.path.join(case, "log"))
    vMax = 0.0
    for t in ts:
        U = fr.lagrangian(os.path.join(case, t, "lagrangian/demCloud/U"))
        vMax = max(vMax, max(math.sqrt(sum(c*c for c in u)) for u in U))
    injected = summ["nInjected"] - nLayer
    ok = ("End" in log.splitlines()[-2:] or log.rstrip().endswith("End")) \
        and refused > 0 and injected > 0 and vMax < 1.0
    row(scene, parameter, "< 1", num(vMax), "-", "ok" if ok else "FAIL",
        "%s; fastest particle [m/s] (injected at 0.05 m/s into a half-covered inlet; a"
        " force explosion would give metres per second); %d injected; %d places refused"
        " and drawn again; largest wall overlap %.3g R" % (note, injected, refused, ovl))


if __name__ == "__main__":
    globals()["cmd_" + sys.argv[2]](*sys.argv[3:])
