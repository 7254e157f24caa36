"""What the tutorials' picture scripts share (python3 with numpy; matplotlib for
the pictures):

    latestTime(CASE)                 the last time folder written (not 0)
    patchValues(CASE, TIME, FIELD, PATCH)
                                     a numpy array of the values of a volField on a
                                     patch (scalars: n, vectors: n x 3), from the
                                     field file of an ascii or binary case
    faceCentres(CASE, TIME, PATCH)   the patch's face centres (n x 3): the boundary
                                     values of C, written by
                                     'postProcess -func writeCellCentres'
    pyplot()                         matplotlib.pyplot on the Agg backend, or None
                                     (with a line saying so) when matplotlib is
                                     missing

The erosion fields carry each wall face's erosion as their patch values
(README.md, 'Results').
"""
import os
import re
import sys

import numpy as np


def latestTime(case):
    times = []
    for d in os.listdir(case):
        try:
            t = float(d)
        except ValueError:
            continue
        if t > 0 and os.path.isdir(os.path.join(case, d)):
            times.append((t, d))
    if not times:
        raise ValueError("no time written after 0 in %s" % case)
    return max(times)[1]


def _nFaces(case, patch):
    text = open(os.path.join(case, "constant/polyMesh/boundary")).read()
    m = re.search(r"\b%s\s*\{[^}]*?nFaces\s+(\d+)\s*;" % re.escape(patch), text, re.S)
    if not m:
        raise ValueError("no patch %s in %s/constant/polyMesh/boundary" % (patch, case))
    return int(m.group(1))


def patchValues(case, time, field, patch):
    """The 'value' entry of PATCH in TIME/FIELD (uniform or nonuniform, ascii or
    binary with 64-bit scalars)."""
    path = os.path.join(case, time, field)
    data = open(path, "rb").read()
    binary = re.search(rb"format\s+binary\s*;", data[:2000]) is not None
    ncomp = 3 if re.search(rb"class\s+vol\w*Vector\w*", data[:2000]) else 1
    bf = data.find(b"boundaryField")
    m = re.compile(rb"\n\s*%s\s*\n\s*\{" % re.escape(patch.encode())).search(data, bf)
    if bf < 0 or not m:
        raise ValueError("no patch %s in %s" % (patch, path))
    v = data.find(b"value", m.end())
    u = re.compile(rb"value\s+uniform\s+(\(([^)]*)\)|[^;\s]+)\s*;").match(data, v)
    if u:
        x = [float(s) for s in (u.group(2) or u.group(1)).split()]
        vals = np.tile(np.array(x), _nFaces(case, patch))
        return vals.reshape(-1, 3) if ncomp == 3 else vals
    n = re.compile(rb"value\s+nonuniform\s+List<\w+>\s*(\d+)\s*\(").match(data, v)
    if not n:
        raise ValueError("cannot read the value of patch %s in %s" % (patch, path))
    count, start = int(n.group(1)), n.end()
    if binary:
        vals = np.frombuffer(data, dtype="<f8", count=count*ncomp, offset=start)
    else:
        depth, i = 1, start
        while depth:
            depth += {ord("("): 1, ord(")"): -1}.get(data[i], 0)
            i += 1
        vals = np.array([float(s) for s in data[start:i - 1].replace(b"(", b" ").replace(b")", b" ").split()])
    if vals.size != count*ncomp:
        raise ValueError("%s, patch %s: %d values, expected %d" % (path, patch, vals.size, count*ncomp))
    return vals.reshape(count, 3) if ncomp == 3 else vals


def faceCentres(case, time, patch):
    return patchValues(case, time, "C", patch)


def pyplot():
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("matplotlib is missing (%s): no pictures" % sys.executable)
        return None
    return plt
