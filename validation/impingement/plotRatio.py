#!/usr/bin/python3
"""Plot E_Finnie / E_s against the impact angle from ratio.csv (one curve per case) with
Finnie's normalised f(alpha) beside it, and print the summary deviations."""
import csv
import math
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt


def finnie_f(alpha, mu):
    s, c = math.sin(alpha), math.cos(alpha)
    if 7.0 * mu * s <= c:
        return 2.0 * mu * (math.sin(2 * alpha) - 7.0 * mu * s * s)
    return 2.0 / 7.0 * c * c


def main(csv_path, png_path):
    rows = list(csv.DictReader(open(csv_path)))
    for r in rows:
        for k in r:
            r[k] = float(r[k])
    cases = {}
    for r in rows:
        cases.setdefault((r["e"], r["mu"], r["speed"], r["size"]), []).append(r)

    es = sorted({k[0] for k in cases}, reverse=True)
    mus = sorted({k[1] for k in cases})
    speeds = sorted({k[2] for k in cases})
    sizes = sorted({k[3] for k in cases})
    colours = ["tab:blue", "tab:orange", "tab:green", "tab:red", "tab:purple", "tab:brown"]
    lstyles = ["--", ":", "-", "-."]
    markers = ["o", "s", "^", "v"]
    ncol = 2
    nrow = (len(es) + 2) // ncol
    fig, axes = plt.subplots(nrow, ncol, figsize=(12, 4.6 * nrow))
    axes = [a for row in axes for a in row]
    from matplotlib.lines import Line2D
    for ax, e in zip(axes, es):
        for key in sorted(k for k in cases if k[0] == e):
            _, mu, speed, d = key
            pts = sorted(cases[key], key=lambda r: r["angle"])
            ax.plot([p["angle"] for p in pts], [p["ratio"] for p in pts],
                    ls=lstyles[speeds.index(speed) % 4], marker=markers[sizes.index(d) % 4],
                    ms=3, lw=0.8, color=colours[mus.index(mu) % len(colours)])
        for mu in mus:
            col = colours[mus.index(mu) % len(colours)]
            ac = math.degrees(math.atan(1.0 / (7.0 * mu)))
            ax.axvline(ac, color=col, lw=0.6, alpha=0.5)
            key = next(k for k in cases if k[0] == e and k[1] == mu)
            pts = sorted(cases[key], key=lambda r: r["angle"])
            ax.plot([p["angle"] for p in pts], [p["rigid_ratio"] for p in pts], color="k",
                    lw=0.7, alpha=0.6)
        ax.axhline(0.25, color="k", lw=1.2)
        ax.set_ylim(0.0, 0.6)
        ax.set_xlim(0, 90)
        ax.set_xlabel("impact angle from the wall surface [deg]")
        ax.set_ylabel("E_Finnie / E_s")
        ax.set_title("e = %g; thin black: rigid body; vertical: tan(alpha) = K/7" % e, fontsize=9)
        ax.grid(alpha=0.3)
        handles = [Line2D([], [], color=colours[i % len(colours)], label="mu = %.2f" % m)
                   for i, m in enumerate(mus)]
        handles += [Line2D([], [], color="grey", ls=lstyles[i % 4], label="%g m/s" % v)
                    for i, v in enumerate(speeds)]
        handles += [Line2D([], [], color="grey", ls="", marker=markers[i % 4],
                           label="d = %g mm" % (dd * 1e3)) for i, dd in enumerate(sizes)]
        ax.legend(handles=handles, fontsize=7, ncol=3, loc="upper left")
    for ax in axes[len(es) + 1:]:
        ax.axis("off")
    ax = axes[len(es)]
    a = [math.radians(0.25 * i) for i in range(361)]
    for mu in mus:
        f = [finnie_f(x, mu) for x in a]
        fm = max(f)
        ax.plot([math.degrees(x) for x in a], [y / fm for y in f],
                color=colours[mus.index(mu) % len(colours)], label="mu = %.2f" % mu)
    ax.set_xlabel("impact angle from the wall surface [deg]")
    ax.set_ylabel("f(alpha) / max f")
    ax.set_title("Finnie's f(alpha), normalised")
    ax.set_xlim(0, 90)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(png_path, dpi=130)


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "ratio.csv",
         sys.argv[2] if len(sys.argv) > 2 else "ratio.png")
