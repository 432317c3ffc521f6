#!/usr/bin/env python3
"""validate_table.py: the EN 50318:2002 validation table of `make demo` (olesim validate) from
Python, and the contact force against position of each case with matplotlib when it is there.

    python3 examples/validate_table.py [--integrator ida|newmark] [--plot FILE.png]

Each case of validation/en50318/ runs as `olesim validate` runs it (the reference model at 250
and 300 km/h, the case's keys); the table is the one that command prints, row by row: value,
EN 50318's band, verdict.  The plot: the raw and the 20 Hz filtered contact force of pantograph
0 along the line, the analysis window shaded, one panel per case (the force axis from the
second to the second-to-last mast: the anchored ends' spikes clipped, as in scripts/plot-run.sh).  Exit 0 when every row passes.
Needs python/olesim on the path (installed by `make install`, or run from the checkout).
"""
import argparse
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "python"))   # the checkout's package, when run from it
import olesim  # noqa: E402


def plot(validation, path):
    try:
        import matplotlib
        matplotlib.use(os.environ.get("MPLBACKEND", "Agg"))
        import matplotlib.pyplot as plt
    except ImportError:
        print("(matplotlib not found: no plot; Debian: apt-get install python3-matplotlib)")
        return
    fig, axes = plt.subplots(len(validation.runs), 1, figsize=(11, 3.2 * len(validation.runs)), squeeze=False)
    for ax, r, v in zip(axes[:, 0], validation.runs, validation):
        w0, w1 = r.summary["window_m"]
        ax.axvspan(w0, w1, color="0.92", label="analysis window")
        ax.plot(r.x_m, r.force_N, lw=0.5, color="0.55", label="contact force")
        ax.plot(r.x_m, r.force_filtered_N, lw=1.2, color="C0", label="filtered (%s)" % r.summary["filter"])
        s = r.pantographs[0]
        ax.set_title("%s, %g km/h: mean %.1f N, sigma %.1f N" % (v["name"], v["speed_kmh"], s["mean_N"], s["std_N"]))
        mx = r.mast_x_m                  # the axis from the forces away from the anchored ends, as plot-run.sh
        inner = (r.x_m >= mx[1]) & (r.x_m <= mx[-2])
        lo, hi = r.force_N[inner].min(), r.force_N[inner].max()
        ax.set_ylim(min(0, lo) - 0.05 * (hi - lo), hi + 0.1 * (hi - lo))
        if r.force_N.max() > hi:
            ax.text(0.01, 0.94, "clipped: %.0f N at the line's end" % r.force_N.max(), transform=ax.transAxes, fontsize=8)
        ax.set_xlabel("position of the contact point (m)")
        ax.set_ylabel("force (N)")
        ax.legend(loc="upper right", fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    print("plot: %s" % path)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--integrator", choices=("ida", "newmark"), help="default: each case's model's")
    ap.add_argument("--plot", default="validate_table.png", help="the force plot (default %(default)s)")
    a = ap.parse_args()
    v = olesim.validate(integrator=a.integrator)
    print(v.table())
    plot(v, a.plot)
    return 0 if v.passed else 1


if __name__ == "__main__":
    sys.exit(main())
