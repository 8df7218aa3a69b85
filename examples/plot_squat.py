#!/usr/bin/python3
"""The squat figures: the left knee against its upper limit (position and velocity) and CoM tracking, for every
run the demo made of the two squat stacks (scripts/demo.sh): the paper's stack (examples/squat_paper.yaml) under
eHQP and iHQP with `mot run`, and the robot stack (examples/squat.yaml) with `mot run` and `mot sim`, plus the
paper's stack in `mot sim`. Reads DIR/<run>/<stem>.csv and the joint table <stem>_joints.csv of each run found.

    /usr/bin/python3 examples/plot_squat.py DIR
"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

KNEE = "LKneeSag"
# (folder, file stem, label, colour, line style)
RUNS = [
    ("paper_ehqp", "squat_paper", "paper stack, eHQP (mot run)", "tab:red", "-"),
    ("paper_ihqp", "squat_paper", "paper stack, iHQP (mot run)", "tab:orange", "-"),
    ("paper_sim", "squat_paper", "paper stack, iHQP (mot sim)", "tab:brown", ":"),
    ("robot_run", "squat", "robot stack (mot run)", "tab:blue", "-"),
    ("robot_sim", "squat", "robot stack (mot sim, measured)", "tab:green", "--"),
]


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
    runs, limit = [], None
    for folder, stem, label, colour, style in RUNS:
        path = os.path.join(out, folder, stem + ".csv")
        if not os.path.exists(path):
            continue
        runs.append((label, colour, style, read_columns(path, names)))
        limit = knee_upper_limit(os.path.join(out, folder, stem + "_joints.csv"))
    if not runs:
        sys.exit(f"plot_squat.py: no squat logs under {out}")

    fig, (ax_q, ax_v) = plt.subplots(2, 1, sharex=True, figsize=(8, 7))
    for label, colour, style, d in runs:
        ax_q.plot(d["t"], d["q_" + KNEE], color=colour, linestyle=style, label=label)
        ax_v.plot(d["t"], d["v_" + KNEE], color=colour, linestyle=style, label=label, linewidth=0.8)
    ax_q.axhline(limit, color="k", linestyle="--", label="URDF upper limit")
    ax_q.set_ylabel(f"{KNEE} position (rad)")
    ax_v.set_ylabel(f"{KNEE} velocity (rad/s)")
    ax_v.set_xlabel("time (s)")
    ax_q.legend(fontsize=8)
    ax_q.set_title("COMAN squat: the knee against its limit")
    fig.tight_layout()
    knee_png = os.path.join(out, "squat_knee.png")
    fig.savefig(knee_png, dpi=100)

    fig, ax = plt.subplots(figsize=(8, 4.5))
    ax.plot(runs[0][3]["t"], runs[0][3]["CoM_ref_z"], "k--", label="reference")
    for label, colour, style, d in runs:
        ax.plot(d["t"], d["CoM_z"], color=colour, linestyle=style, label=label)
    ax.set_xlabel("time (s)")
    ax.set_ylabel("CoM height (m)")
    ax.set_title("COMAN squat: CoM tracking")
    ax.legend(fontsize=8)
    fig.tight_layout()
    com_png = os.path.join(out, "squat_com.png")
    fig.savefig(com_png, dpi=100)
    print(f"squat figures: {knee_png} {com_png}")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "out/demo")
