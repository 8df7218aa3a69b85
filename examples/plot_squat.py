#!/usr/bin/python3
"""Plots of the squat (examples/squat.cpp): the knee against its upper limit, and CoM tracking, eHQP vs iHQP.

    /usr/bin/python3 examples/plot_squat.py OUT_DIR     (reads OUT_DIR/squat_{ehqp,ihqp}.csv)
"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    return {k: [float(r[k]) for r in rows] for k in rows[0] if k != "status"}


def main(out):
    runs = {name: read(os.path.join(out, f"squat_{name}.csv")) for name in ("ehqp", "ihqp")}
    colors = {"ehqp": "tab:red", "ihqp": "tab:blue"}

    fig, (ax_q, ax_v) = plt.subplots(2, 1, sharex=True, figsize=(7, 6))
    for name, d in runs.items():
        ax_q.plot(d["t"], d["knee_q"], color=colors[name], label=f"{name.upper()} LKneeSag")
        ax_v.plot(d["t"], d["knee_v"], color=colors[name], label=name.upper())
    ax_q.plot(runs["ihqp"]["t"], runs["ihqp"]["knee_q_max"], "k--", label="upper limit")
    ax_q.set_ylabel("knee position (rad)")
    ax_v.set_ylabel("knee velocity (rad/s)")
    ax_v.set_xlabel("time (s)")
    ax_q.legend()
    ax_v.legend()
    ax_q.set_title("COMAN squat: left knee")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "squat_knee.png"), dpi=100)

    fig, ax = plt.subplots(figsize=(7, 4))
    ax.plot(runs["ihqp"]["t"], runs["ihqp"]["com_ref_z"], "k--", label="reference")
    for name, d in runs.items():
        ax.plot(d["t"], d["com_z"], color=colors[name], label=name.upper())
    ax.set_xlabel("time (s)")
    ax.set_ylabel("CoM height (m)")
    ax.set_title("COMAN squat: CoM tracking")
    ax.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(out, "squat_com.png"), dpi=100)
    print(f"plots: {os.path.join(out, 'squat_knee.png')} {os.path.join(out, 'squat_com.png')}")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "out")
