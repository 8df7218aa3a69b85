"""MoT's QP engine beside peer solvers, on the same problems in the same run.

    scripts/deps.sh && cmake --build --preset release --target mot_qp_suite_dump
    .venv/bin/python bench/qp_peers.py [--build build/release] [--min-n 100]

mot_qp_suite_dump (bench/qp_peers/dump_suites.cpp) writes the engine's two suites (the hard suite of
tests/common/qp_suite.h and the walking-MPC QPs of tests/qp/qp_mpc_test.cpp) with the engine's statuses,
judged answers and median cold-solve times; this script then solves each problem with the peers of
requirements.txt (DAQP, a dense dual active-set solver like MoT's, and ProxQP dense, an augmented
Lagrangian one) told the same absolute accuracy, judges every answer with the same criteria (qpbenchmark's:
the real problem's primal residual, dual residual and duality gap, each at most the accuracy), and prints
per solver and accuracy: correct statuses, success, and times (median, p90, max) on the problems of n ≥
--min-n, with the median of MoT's time / the peer's time per problem. By default only the problems of
n ≥ --min-n are solved (--all: every one). Times are wall clock around one
call, the median of repeated cold solves; the peers' include their Python binding's overhead (some µs),
which matters on small problems only: hence --min-n.
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile
import time

import numpy as np

ACCURACIES = ["1e-09", "1e-06", "1e-03"]


def load(folder):
    with open(os.path.join(folder, "suites.json")) as f:
        problems = json.load(f)
    data = np.fromfile(os.path.join(folder, "suites.bin"), dtype=np.float64)
    for p in problems:
        for key in ("H", "g", "A", "lA", "uA", "l", "u"):
            where = p[key]
            rows, cols = where["shape"]
            a = data[where["offset"]:where["offset"] + rows * cols].reshape(rows, cols)
            p[key] = a if key in ("H", "A") else a.ravel()
    return problems


def judge(p, x, y, z):
    """qpbenchmark's residuals (as tests/common/qp_suite.cpp's judge): H x + g + Aᵀy + z = 0."""
    H, g, A, lA, uA, l, u = (p[k] for k in ("H", "g", "A", "lA", "uA", "l", "u"))
    # A multiplier pushing against a missing side (a solver's rounding, 1e-15 on a one-sided row) would make
    # the gap infinite: it is zeroed first, which the dual residual then counts.
    y = np.where((y > 0) & np.isinf(uA) | (y < 0) & np.isinf(lA), 0.0, y)
    if l.size:
        z = np.where((z > 0) & np.isinf(u) | (z < 0) & np.isinf(l), 0.0, z)
    ax = A @ x
    primal = max(0.0, np.max(lA - ax, initial=0.0), np.max(ax - uA, initial=0.0))
    if l.size:
        primal = max(primal, np.max(l - x, initial=0.0), np.max(x - u, initial=0.0))
    stat = H @ x + g + A.T @ y + (z if l.size else 0.0)
    dual = float(np.max(np.abs(stat), initial=0.0))

    def support(mult, lo, hi):
        with np.errstate(invalid="ignore"):
            up = np.where(mult > 0, np.where(np.isinf(hi), np.inf, mult * hi), 0.0)
            down = np.where(mult < 0, np.where(np.isinf(lo), np.inf, mult * lo), 0.0)
        return np.sum(np.longdouble(up)) + np.sum(np.longdouble(down))

    gap = np.longdouble(x) @ (np.longdouble(H) @ np.longdouble(x)) + np.longdouble(g) @ np.longdouble(x)
    gap += support(y, lA, uA)
    if l.size:
        gap += support(z, l, u)
    return float(primal), dual, float(abs(gap))


def timed(f):
    """The median wall time (µs) of repeated calls (at least 3, up to 50 or 50 ms) and the last result."""
    times, spent, out = [], 0.0, None
    while (len(times) < 3 and spent < 0.5) or (spent < 0.05 and len(times) < 50):
        t0 = time.perf_counter()
        out = f()
        s = time.perf_counter() - t0
        times.append(s * 1e6)
        spent += s
    return float(np.median(times)), out


def solve_daqp(p, accuracy):
    import daqp
    n, l, u = p["n"], p["l"], p["u"]
    # DAQP reads leading entries of the bounds beyond A's rows as simple bounds on x.
    upper = np.concatenate([u if l.size else np.zeros(0), p["uA"]])
    lower = np.concatenate([l if l.size else np.zeros(0), p["lA"]])
    big = 1e30  # DAQP's infinity
    upper = np.where(np.isinf(upper), big, upper)
    lower = np.where(np.isinf(lower), -big, lower)
    sense = np.zeros(upper.size, dtype=np.int32)
    sense[lower == upper] = 5  # equalities
    H, g, A = np.ascontiguousarray(p["H"]), p["g"].copy(), np.ascontiguousarray(p["A"])

    def run():
        return daqp.solve(H, g, A, upper, lower, sense, primal_tol=accuracy, dual_tol=accuracy, iter_limit=10000)

    t, (x, _, flag, info) = timed(run)
    status = {1: "Optimal", 2: "Optimal", -1: "Infeasible", -3: "Unbounded", -4: "IterationLimit"}.get(flag, f"flag {flag}")
    lam = np.asarray(info["lam"])
    nb = n if l.size else 0
    return status, np.asarray(x), lam[nb:], lam[:nb], t


def solve_proxqp(p, accuracy):
    import proxsuite
    n, m, l, u = p["n"], p["m"], p["l"], p["u"]
    C = np.vstack([p["A"], np.eye(n)]) if l.size else p["A"]
    lo = np.concatenate([p["lA"], l]) if l.size else p["lA"]
    hi = np.concatenate([p["uA"], u]) if l.size else p["uA"]
    big = 1e20
    lo, hi = np.where(np.isinf(lo), -big, lo), np.where(np.isinf(hi), big, hi)

    def run():
        qp = proxsuite.proxqp.dense.QP(n, 0, C.shape[0])
        qp.settings.eps_abs = accuracy
        qp.settings.eps_rel = 0.0
        qp.settings.check_duality_gap = True  # as qpbenchmark runs it: else an answer off by its gap is SOLVED
        qp.settings.eps_duality_gap_abs = accuracy
        qp.settings.eps_duality_gap_rel = 0.0
        # ProxQP's default 10,000 outer iterations spend minutes on some infeasible problems.
        qp.settings.max_iter = 1000
        qp.settings.verbose = False
        qp.init(p["H"], p["g"], None, None, C, lo, hi)
        qp.solve()
        return qp.results

    t, r = timed(run)
    s = str(r.info.status)
    status = ("Optimal" if s.endswith("PROXQP_SOLVED") else "Infeasible" if "INFEASIBLE" in s
              else "IterationLimit" if "MAX_ITER" in s else s.split(".")[-1])
    z = np.asarray(r.z)
    return status, np.asarray(r.x), z[:m], (z[m:] if l.size else np.zeros(0)), t


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--build", default=os.path.join(here, "..", "build", "release"))
    ap.add_argument("--min-n", type=int, default=100)
    ap.add_argument("--all", action="store_true", help="every problem, not only those of n >= --min-n (slow: "
                    "peers spend seconds at their iteration limits)")
    ap.add_argument("--verbose", action="store_true", help="every answer, as it comes, on stderr")
    args = ap.parse_args()
    with tempfile.TemporaryDirectory() as folder:
        dump = os.path.join(args.build, "bench", "mot_qp_suite_dump")
        subprocess.run([dump, folder], check=True, stderr=subprocess.DEVNULL)
        problems = load(folder)
    if not args.all:
        problems = [p for p in problems if p["n"] >= args.min_n]
    peers = {"DAQP": solve_daqp, "ProxQP": solve_proxqp}
    print(f"{len(problems)} problems ({sum(p['n'] >= args.min_n for p in problems)} of n >= {args.min_n}); "
          f"times in µs, medians of cold solves; ratio = MoT's time / the peer's, median over the problems")
    for acc in ACCURACIES:
        a = float(acc)
        rows = {"MoT": []}
        for name in peers:
            rows[name] = []
        for p in problems:
            mine = p["mot"][acc]
            rows["MoT"].append((p, mine["status"], mine["accepted"], mine["time_us"]))
            for name, solve in peers.items():
                try:
                    status, x, y, z, t = solve(p, a)
                except Exception as e:  # a peer refusing a problem counts as a failed answer
                    status, x, y, z, t = f"error {type(e).__name__}", None, None, None, float("nan")
                ok = False
                if status == "Optimal" and p["feasible"] and x is not None and np.all(np.isfinite(x)):
                    ok = max(judge(p, x, y, z)) <= a
                rows[name].append((p, status, ok, t))
                if args.verbose:
                    print(f"  {acc} {p['name']:24} n {p['n']:4} {name:7} {status:16} {'ok' if ok else '--'} {t:10.1f} µs"
                          f"  (MoT {mine['status']}, {mine['time_us']:.1f} µs)", file=sys.stderr, flush=True)
        print(f"\naccuracy {acc}")
        print(f"  {'solver':8} {'correct':>8} {'success':>8}   n >= {args.min_n}: {'median':>9} {'p90':>9} "
              f"{'max':>9} {'MoT/peer':>9}")
        mot_time = {id(p): t for p, _, _, t in rows["MoT"]}
        for name, r in rows.items():
            # Correct (qpbenchmark's sense): no Optimal that the judge refuses, no Infeasible on a feasible
            # problem; a failure status on a feasible problem is a miss, not a wrong answer.
            correct = sum((s != "Optimal") if not p["feasible"] else (ok or s not in ("Optimal", "Infeasible"))
                          for p, s, ok, _ in r)
            success = sum(ok for _, _, ok, _ in r)
            big = [t for p, _, _, t in r if p["n"] >= args.min_n and np.isfinite(t)]
            ratio = [mot_time[id(p)] / t for p, _, _, t in r if p["n"] >= args.min_n and np.isfinite(t) and t > 0]
            feasible = sum(p["feasible"] for p, _, _, _ in r)
            print(f"  {name:8} {100 * correct / len(r):7.1f}% {100 * success / feasible:7.1f}%   "
                  f"{np.median(big):18.1f} {np.percentile(big, 90):9.1f} {np.max(big):9.1f} "
                  f"{'' if name == 'MoT' else f'{np.median(ratio):9.2f}'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
