#!/usr/bin/env python3
"""Summarise an ASCII OpenFOAM volField: cell count, min/max of the magnitude, finiteness.

    foamField.py FILE            prints 'n=<cells> min=<..> max=<..> finite=<yes|no>'
    foamField.py FILE --max M    also exits 1 when max |value| > M
Exit status 0 when every value is finite (and below M), 1 otherwise, 2 on a file it
cannot read. Used by the case tests; the field must be written with writeFormat ascii.
"""
import math, re, sys

def internal_values(text):
    i = text.find("internalField")
    if i < 0:
        raise ValueError("no internalField entry")
    rest = text[i + len("internalField"):].lstrip()
    if rest.startswith("uniform"):
        body = rest[len("uniform"):].split(";", 1)[0]
        vals = [float(x) for x in re.findall(r"[-+0-9.eE]+|nan|inf", body, re.I)]
        return 1, [vals]
    m = re.match(r"nonuniform\s+List<(\w+)>\s*(\d+)\s*\(", rest)
    if not m:
        raise ValueError("internalField is neither uniform nor nonuniform List<...> ascii")
    n = int(m.group(2))
    body = rest[m.end():]
    end = body.find("\n)")
    body = body[:end]
    if m.group(1) == "scalar":
        vals = [[float(x)] for x in body.split()]
    else:
        vals = [[float(x) for x in t.split()] for t in re.findall(r"\(([^()]*)\)", body)]
    if len(vals) != n:
        raise ValueError("expected %d values, read %d" % (n, len(vals)))
    return n, vals

def main():
    if len(sys.argv) < 2:
        print(__doc__)
        return 2
    limit = None
    if "--max" in sys.argv:
        limit = float(sys.argv[sys.argv.index("--max") + 1])
    try:
        with open(sys.argv[1]) as fh:
            n, vals = internal_values(fh.read())
    except (OSError, ValueError) as err:
        print("cannot read %s: %s" % (sys.argv[1], err))
        return 2
    mags = [math.sqrt(sum(c * c for c in v)) for v in vals]
    finite = all(math.isfinite(c) for v in vals for c in v)
    lo, hi = min(mags), max(mags)
    print("n=%d min=%g max=%g finite=%s" % (n, lo, hi, "yes" if finite else "no"))
    if not finite or (limit is not None and hi > limit):
        return 1
    return 0

if __name__ == "__main__":
    sys.exit(main())
