#!/usr/bin/python3
"""scipy SLSQP peer of tests/benchmarks/optimizer_benchmark.cpp.

Solves the same Problem 1 instances (eq. 10 with the smooth distance cost) from the same starts
with scipy.optimize.minimize(method="SLSQP"), using its own numpy implementation of the cost and
gradient, and prints one JSON object: the per-start median time and every instance's answer.

Instances (identical to the C++ benchmark): the paper's 300 x 200 mm tray with Fig. 3's
rectangles (x in [-0.145, -0.05] and [0.05, 0.145], y in [-0.095, 0.095]); COM i at the Halton
point (base 2, base 3) scaled onto [-0.14, 0.14] x [-0.09, 0.09]; weights cycling over
(alpha, beta) = (10, 0), (0, 100), (10, 100); gamma = 1000, d_min = 0.15 m; start at the two
rectangles' centres. Variables are scaled by the regions' half-size, as in the C++ solver.

Run by hand (Debian's python3-scipy):  /usr/bin/python3 tests/benchmarks/scipy_slsqp_peer.py
"""
import json
import sys
import time

import numpy as np
from scipy.optimize import minimize

R1 = (-0.145, -0.095, -0.05, 0.095)
R2 = (0.05, -0.095, 0.145, 0.095)
WEIGHTS = [(10.0, 0.0), (0.0, 100.0), (10.0, 100.0)]
GAMMA, D_MIN = 1000.0, 0.15


def halton(i, base):
    f, r = 1.0, 0.0
    while i > 0:
        f /= base
        r += f * (i % base)
        i //= base
    return r


def instances(count):
    out = []
    for i in range(count):
        com = np.array([-0.14 + 0.28 * halton(i + 1, 2), -0.09 + 0.18 * halton(i + 1, 3)])
        alpha, beta = WEIGHTS[i % 3]
        out.append((com, alpha, beta))
    return out


def cost_and_grad(p, com, alpha, beta):
    """eq. (10) with c = (d_min - |p_r|)^2 below d_min; p = [x1, y1, x2, y2] in metres."""
    p1, p2 = p[:2], p[2:]
    d = p2 - p1
    s = max(d @ d, 1e-12)
    u = com - p1
    t = (u @ d) / s                      # r'_1, eq. (3)
    e = 2.0 * t - 1.0                    # r'_1 - r'_2
    r_a = u - t * d                      # eq. (5)
    f = alpha * e * e + beta * (r_a @ r_a)
    dt1 = (2.0 * t * d - d - u) / s
    dt2 = (u - 2.0 * t * d) / s
    g1 = 4.0 * alpha * e * dt1 - 2.0 * beta * (1.0 - t) * r_a
    g2 = 4.0 * alpha * e * dt2 - 2.0 * beta * t * r_a
    n = np.sqrt(d @ d)
    if n < D_MIN:
        f += GAMMA * (D_MIN - n) ** 2
        if n > 0.0:
            dc = -2.0 * (D_MIN - n) * d / n
            g1 = g1 - GAMMA * dc
            g2 = g2 + GAMMA * dc
    return f, np.concatenate([g1, g2])


def main():
    count = int(sys.argv[1]) if len(sys.argv) > 1 else 90
    repeats = int(sys.argv[2]) if len(sys.argv) > 2 else 5
    lo = np.array([min(R1[0], R2[0]), min(R1[1], R2[1])])
    hi = np.array([max(R1[2], R2[2]), max(R1[3], R2[3])])
    centre, half = 0.5 * (lo + hi), 0.5 * float(np.max(hi - lo))

    def to_p(x):
        return np.concatenate([centre + half * x[:2], centre + half * x[2:]])

    bounds = [((R1[0] - centre[0]) / half, (R1[2] - centre[0]) / half),
              ((R1[1] - centre[1]) / half, (R1[3] - centre[1]) / half),
              ((R2[0] - centre[0]) / half, (R2[2] - centre[0]) / half),
              ((R2[1] - centre[1]) / half, (R2[3] - centre[1]) / half)]
    start_p = np.array([0.5 * (R1[0] + R1[2]), 0.5 * (R1[1] + R1[3]),
                        0.5 * (R2[0] + R2[2]), 0.5 * (R2[1] + R2[3])])
    x0 = np.concatenate([(start_p[:2] - centre) / half, (start_p[2:] - centre) / half])
    times, answers = [], []
    for com, alpha, beta in instances(count):
        def fun(x):
            f, g = cost_and_grad(to_p(x), com, alpha, beta)
            return f, g * half
        best = None
        for _ in range(repeats):
            t0 = time.perf_counter()
            res = minimize(fun, x0, jac=True, method="SLSQP", bounds=bounds,
                           options={"ftol": 1e-12, "maxiter": 200})
            times.append(time.perf_counter() - t0)
            best = res
        p = to_p(best.x)
        answers.append({"cost": float(best.fun), "p": [float(v) for v in p],
                        "nfev": int(best.nfev), "success": bool(best.success)})
    print(json.dumps({"median_us": 1e6 * float(np.median(times)), "instances": count,
                      "answers": answers}))


if __name__ == "__main__":
    main()
