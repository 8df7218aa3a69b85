#!/usr/bin/python3
"""The torque-controlled COMAN figures (examples/torque_control.cpp, run by scripts/demo.sh): the squat's CoM
against its reference, each sole's slip on the two rocks with and without friction cones (and standing on flat
ground), and the torque load max|τ_i|/τ_max,i of every run. Reads DIR/torque_<run>.csv, writes
DIR/torque_control.png.

    /usr/bin/python3 examples/plot_torque.py DIR
"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

RUNS = [
    ("stand", "standing, flat ground", "tab:blue"),
    ("squat", "squat into the knee limits (reference 0.2 m)", "tab:green"),
    ("rocks", "two rocks, cones (μ 0.5)", "tab:orange"),
    ("rocks_nocone", "two rocks, no cones", "tab:red"),
]


def read(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    return {k: [float(r[k]) for r in rows] for k in rows[0] if k != "status"} if rows else {}


def main(out):
    data = {}
    for name, _, _ in RUNS:
        path = os.path.join(out, f"torque_{name}.csv")
        if os.path.exists(path):
            data[name] = read(path)
    fig, ax = plt.subplots(1, 3, figsize=(16, 4.5))
    if "squat" in data:
        d = data["squat"]
        ax[0].plot(d["t"], d["com_ref_z"], "k--", label="reference")
        ax[0].plot(d["t"], d["com_z"], color="tab:green", label="CoM (simulated)")
        ax[0].set(title="squat: CoM height (the knees reach their limit 0.134 m down)", xlabel="t (s)", ylabel="m")
        ax[0].legend()
    for name, label, colour in RUNS:
        if name not in data or not data[name]:
            continue
        d = data[name]
        slip = [max(a, b, 1e-9) for a, b in zip(d["slip_l"], d["slip_r"])]
        ax[1].semilogy(d["t"], slip, color=colour, label=label)
        ax[2].plot(d["t"], d["torque_load"], color=colour, label=label)
    ax[1].axhline(1e-3, color="k", lw=0.8, ls=":")
    ax[1].set(title="sole slip in the contact plane (worst sole)", xlabel="t (s)", ylabel="m")
    ax[1].legend(fontsize=8)
    ax[2].axhline(1.0, color="k", lw=0.8, ls=":")
    ax[2].set(title="torque load max |τ| / τ_max", xlabel="t (s)", ylim=(0, 1.1))
    ax[2].legend(fontsize=8)
    fig.suptitle("torque-controlled COMAN in MuJoCo: inverse dynamics x = [q̈ ; w_l ; w_r], iHQP")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "torque_control.png"), dpi=110)


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "out/demo")
