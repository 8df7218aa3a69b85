#!/usr/bin/python3
"""The squat figures of the founding paper, eHQP beside iHQP: the left knee against its upper limit (position and
velocity), and CoM tracking. Reads the logs of `mot run examples/squat.yaml` (DIR/ehqp/squat.csv, DIR/ihqp/squat.csv
and the joint table squat_joints.csv).

    /usr/bin/python3 examples/plot_squat.py DIR
"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

KNEE = "LKneeSag"


def read_columns(path, names):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    return {n: [float(r[n]) for r in rows] for n in names}


def knee_upper_limit(path):
    with open(path, newline="") as f:
        for row in csv.DictReader(f):
            if row["name"] == "q_" + KNEE:
                return float(row["q_max"])
    raise KeyError(KNEE)


def main(out):
    names = ["t", "q_" + KNEE, "v_" + KNEE, "CoM_z", "CoM_ref_z"]
    runs = {s: read_columns(os.path.join(out, s, "squat.csv"), names) for s in ("ehqp", "ihqp")}
    limit = knee_upper_limit(os.path.join(out, "ihqp", "squat_joints.csv"))
    colors = {"ehqp": "tab:red", "ihqp": "tab:blue"}

    fig, (ax_q, ax_v) = plt.subplots(2, 1, sharex=True, figsize=(7, 6))
    for s, d in runs.items():
        ax_q.plot(d["t"], d["q_" + KNEE], color=colors[s], label=s.replace("hqp", "HQP"))
        ax_v.plot(d["t"], d["v_" + KNEE], color=colors[s], label=s.replace("hqp", "HQP"))
    ax_q.axhline(limit, color="k", linestyle="--", label="upper limit")
    ax_q.set_ylabel(f"{KNEE} position (rad)")
    ax_v.set_ylabel(f"{KNEE} velocity (rad/s)")
    ax_v.set_xlabel("time (s)")
    ax_q.legend()
    ax_v.legend()
    ax_q.set_title("COMAN squat: knee against its limit")
    fig.tight_layout()
    knee_png = os.path.join(out, "squat_knee.png")
    fig.savefig(knee_png, dpi=100)

    fig, ax = plt.subplots(figsize=(7, 4))
    ax.plot(runs["ihqp"]["t"], runs["ihqp"]["CoM_ref_z"], "k--", label="reference")
    for s, d in runs.items():
        ax.plot(d["t"], d["CoM_z"], color=colors[s], label=s.replace("hqp", "HQP"))
    ax.set_xlabel("time (s)")
    ax.set_ylabel("CoM height (m)")
    ax.set_title("COMAN squat: CoM tracking")
    ax.legend()
    fig.tight_layout()
    com_png = os.path.join(out, "squat_com.png")
    fig.savefig(com_png, dpi=100)
    print(f"squat figures: {knee_png} {com_png}")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "out/demo")
