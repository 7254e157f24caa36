#!/usr/bin/env python3
"""Convert DPMFoam's kinematicCloudPositions (a list of (x y z)) into the
'positions' injector format of demErosionFoam: a list of ((x y z) d).
Usage: convertPositions.py <kinematicCloudPositions> <particlePositions> <d>"""
import re
import sys

src, dst, d = sys.argv[1], sys.argv[2], float(sys.argv[3])
text = open(src).read()
text = re.sub(r"/\*.*?\*/", "", text, flags=re.S)   # block comments
text = re.sub(r"//[^\n]*", "", text)                # line comments
text = re.sub(r"FoamFile\s*\{.*?\}", "", text, flags=re.S)
num = r"([-+0-9.eE]+)"
pts = re.findall(r"\(\s*" + num + r"\s+" + num + r"\s+" + num + r"\s*\)", text)
with open(dst, "w") as fh:
    fh.write("// ((x y z) d), converted from DPMFoam's Goldschmidt kinematicCloudPositions\n")
    fh.write("%d\n(\n" % len(pts))
    for p in pts:
        fh.write("((%s %s %s) %g)\n" % (p[0], p[1], p[2], d))
    fh.write(")\n")
print("%d particles" % len(pts))
