#!/usr/bin/python3
"""Plots of any `mot run` log (columns: mot/io/run.h): joint positions against their limits, and task costs/errors.

    /usr/bin/python3 examples/plot_run.py OUT/NAME.csv [--joints J1,J2,...] [--out DIR] [--every N]

Reads OUT/NAME.csv and, for the limits, OUT/NAME_joints.csv (written next to it by `mot run`). Without --joints
it plots the four joints that came closest to a limit. Writes DIR/NAME_q.png and DIR/NAME_tasks.png (DIR
defaults to the CSV's folder) and prints their paths. --every N reads every N-th row (and the last) only, so that
a long run's CSV is plotted in bounded memory (`mot run` passes it when the run's log was too long to keep in
memory: mot/io/run.h, RunOptions).
"""
import argparse
import csv
import math
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read_columns(path, every=1):
    with open(path, newline="") as f:
        reader = csv.reader(f)
        header = next(reader)
        if every <= 1:
            rows = [[float(x) for x in r] for r in reader if r]
        else:
            rows, last, kept = [], None, False
            for k, r in enumerate(r for r in reader if r):
                last, kept = r, k % every == 0
                if kept:
                    rows.append([float(x) for x in r])
            if last is not None and not kept:
                rows.append([float(x) for x in last])
    return {name: [r[i] for r in rows] for i, name in enumerate(header)}, header


def read_limits(path):
    limits = {}
    if os.path.exists(path):
        with open(path, newline="") as f:
            for r in csv.DictReader(f):
                limits[r["name"]] = (float(r["q_min"]), float(r["q_max"]))
    return limits


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("csv")
    parser.add_argument("--joints", default="", help="comma-separated joint names (default: closest to a limit)")
    parser.add_argument("--out", default="")
    parser.add_argument("--every", type=int, default=1, help="read every N-th row (and the last)")
    args = parser.parse_args()

    data, header = read_columns(args.csv, args.every)
    stem = os.path.splitext(os.path.basename(args.csv))[0]
    out = args.out or os.path.dirname(os.path.abspath(args.csv))
    limits = read_limits(os.path.join(os.path.dirname(os.path.abspath(args.csv)), stem + "_joints.csv"))
    t = data["t"]

    if args.joints:
        joints = ["q_" + j if not j.startswith("q_") else j for j in args.joints.split(",")]
        missing = [j for j in joints if j not in data]
        if missing:
            raise SystemExit(f"plot_run.py: no column {', '.join(missing)} in {args.csv}")
    else:
        def closest(name):
            lo, hi = limits.get(name, (-math.inf, math.inf))
            return min(min(q - lo, hi - q) for q in data[name])
        candidates = [n for n in limits if n in data and math.isfinite(limits[n][0] + limits[n][1])]
        joints = sorted(candidates, key=closest)[:4]

    fig, axes = plt.subplots(max(len(joints), 1), 1, sharex=True, figsize=(7, 2.2 * max(len(joints), 1)), squeeze=False)
    for ax, name in zip(axes[:, 0], joints):
        ax.plot(t, data[name], label=name[2:])
        if name in limits:
            lo, hi = limits[name]
            for value, style in ((lo, "k--"), (hi, "k:")):
                if math.isfinite(value):
                    ax.plot([t[0], t[-1]], [value, value], style, linewidth=1)
        ax.set_ylabel("rad or m")
        ax.legend(loc="best")
    axes[-1, 0].set_xlabel("time (s)")
    axes[0, 0].set_title(f"{stem}: joint positions and limits (dashed lower, dotted upper)")
    fig.tight_layout()
    q_png = os.path.join(out, stem + "_q.png")
    fig.savefig(q_png, dpi=90)
    plt.close(fig)

    costs = [c for c in header if c.endswith("_cost")]
    errors = [c for c in header if c.endswith("_error")]
    fig, (ax_c, ax_e) = plt.subplots(2, 1, sharex=True, figsize=(7, 6))
    # Log axes reach 14 decades below each axis's largest value: an exact 0 (a task met at t = 0) sits on
    # the floor instead of stretching the axis to 1e-300.
    def semilog(ax, columns, suffix):
        largest = max((v for c in columns for v in data[c] if math.isfinite(v)), default=0.0)
        floor = largest * 1e-14 if largest > 0 else 1e-300
        for c in columns:
            ax.semilogy(t, [max(v, floor) for v in data[c]], label=c[: -len(suffix)])
        if largest > 0:
            ax.set_ylim(bottom=floor)

    semilog(ax_c, costs, "_cost")
    semilog(ax_e, errors, "_error")
    ax_c.set_ylabel("task cost ½‖Ax − b‖²_W")  # x: v, the wrenches or [q̈ ; wrenches]
    ax_e.set_ylabel("task error ‖e‖")
    ax_e.set_xlabel("time (s)")
    for ax in (ax_c, ax_e):
        if ax.lines:
            ax.legend(loc="best", fontsize="small")
    ax_c.set_title(f"{stem}: tasks")
    fig.tight_layout()
    tasks_png = os.path.join(out, stem + "_tasks.png")
    fig.savefig(tasks_png, dpi=90)
    plt.close(fig)
    print(q_png, tasks_png)


if __name__ == "__main__":
    main()
