#!/usr/bin/python3
"""The C++ core against vectorised NumPy, side by side (issue 11; docs/decisions.md D-BENCH-1).

The same geometry as the core, written again in NumPy for one 1801-sample curve (0.1 deg steps
on [0, 180 deg]):
  spring_cam          core/torque/src/spring_cam.cpp: the cam and roller tangent geometry of the
                      appendix (exact-tangent variant, the studio's), tabulated on 0.75 deg cam
                      nodes and inverted by Newton on the Hermite cubic, as the core does
  pulley_hit_pose     core/torque/src/pulley_geometry.cpp + pulley.cpp: the rope path A'B'
  motorised_hit_sase  the same rope with the fixed pulley, plus the PATA fixed point of seed 002
                      eq. 9 (motorised_setting.cpp)
  load                core/anthropometry/src/arm_load.cpp: g (A sin t + B sin(t + phi)), Winter
                      table, 1.75 m, 70 kg, elbow 30 deg, 1 kg tool at the hand

Each NumPy curve is checked against what `exostudio-cli curve --csv` / `load --csv` writes for the
same inputs (max |numpy - c++| / max |c++| <= 1e-9 for torque and energy), then timed; the C++
is timed in the same run by exo_bench's BM_SideBySide* (bench/bench_side_by_side.cpp), median of
--repetitions runs each; both in CPU time, which other work on a shared machine disturbs less
than wall time. The table: C++ us, NumPy us, ratio, target, pass/fail. Exit 1 when a
check or a target fails.

Run: tools/bench.sh --compare   (or: bench/numpy_baseline.py --cli CLI --bench EXO_BENCH)
     bench/numpy_baseline.py --cli CLI --check-only   checks the numbers, no timing
"""

import argparse
import csv
import json
import math
import os
import statistics
import subprocess
import sys
import tempfile
import time
import timeit

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ASSETS = os.path.join(HERE, "..", "assets")
PI = math.pi
TWO_PI = 2.0 * PI
TOL = 1e-9


def deg_to_rad(d):
    return d * PI / 180.0  # exo::degToRad, same rounding


def angle_grid(step_rad, max_rad):
    """exo::makeAngleGrid."""
    n = int(math.floor(max_rad / step_rad + 1e-9))
    g = np.arange(n + 1, dtype=float) * step_rad
    if max_rad - g[-1] > 1e-12:
        g = np.append(g, max_rad)
    return g


def preset_params(name):
    with open(os.path.join(ASSETS, "presets", name + ".json"), encoding="utf-8") as f:
        return json.load(f)["params"]


# --- spring-cam (spring_cam.cpp, exact tangent) -------------------------------------------------
NODES_PER_PI = 240


def cam_cable(p, gamma):
    """exactCable for an array of cam angles: travel, arm, wrap, free length (nan: no tangent)."""
    r, dr, r3, h, w = p["r"], p["dr"], p["r3"], p["h"], p["w"]
    l1 = math.sqrt(h * h + w * w)
    px, py = w / l1, -h / l1
    beta1 = math.atan2(h, w)
    ox = dr * np.cos(gamma)
    oy = dr * np.sin(gamma)
    dx = w - ox
    dy = -h - oy
    l2sq = dx * dx + dy * dy
    rs = r + r3
    disc = l2sq - rs * rs
    ok = disc > 0.0
    l2 = np.sqrt(l2sq)
    l3 = np.sqrt(np.where(ok, disc, 1.0))
    ux, uy = dx / l2, dy / l2
    nx, ny = -uy, ux
    rho, sig = rs / l2, l3 / l2
    vx, vy = rho * ux + sig * nx, rho * uy + sig * ny
    tx, ty = sig * ux - rho * nx, sig * uy - rho * ny
    bx, by = ox + r * vx, oy + r * vy
    ang_v = -beta1 + np.arctan2(px * vy - py * vx, px * vx + py * vy)
    arm = -(bx * ty - by * tx)
    wrap = gamma - ang_v
    travel = r * wrap + l3 - r3 * ang_v
    return travel, arm, wrap, np.where(ok, l3, -1.0)


def hermite(t, x0, s0, x1, s1):
    t2 = t * t
    t3 = t2 * t
    return ((2 * t3 - 3 * t2 + 1) * x0 + (t3 - 2 * t2 + t) * s0 + (-2 * t3 + 3 * t2) * x1
            + (t3 - t2) * s1)


def spring_cam_curve(p, theta):
    k, r0, l0, alpha0 = p["k"], p["r0"], p["l0"], p["alpha_0"]
    n = NODES_PER_PI
    dg = PI / n
    # Cable B at node i is the cable at cam angle (n - i) dg, cable A at i dg (eq. A-5). B first:
    # its travel gives the hinge angle, which says how many nodes the grid needs.
    i = np.arange(0, 2 * n + 1)
    xb, arm_b, wrap_b, free_b = cam_cable(p, (n - i) * dg)
    mb = -arm_b
    x20 = xb[0]
    alpha = alpha0 - np.abs(xb - x20) / r0
    alpha[0] = alpha0
    theta_min = max(0.0, float(theta.min()))
    reach = np.nonzero(alpha <= theta_min)[0]
    if reach.size == 0:
        raise ValueError("the cam would have to turn more than a full revolution")
    last = int(reach[0])
    keep = slice(0, last + 1)
    xb, mb, alpha, wrap_b, free_b = xb[keep], mb[keep], alpha[keep], wrap_b[keep], free_b[keep]
    xa, ma, wrap_a, free_a = cam_cable(p, i[keep] * dg)
    x10 = xa[0]
    loaded = xa - x10 > l0
    if ((free_a < 0).any() or (free_b < 0).any() or (wrap_a <= 0).any()
            or (wrap_a >= TWO_PI).any() or (wrap_b <= 0).any() or (wrap_b >= TWO_PI).any()
            or (-mb <= 0).any() or (loaded & (ma <= 0)).any()):
        raise ValueError("invalid spring-cam geometry")

    torque = np.zeros_like(theta)
    energy = np.zeros_like(theta)
    act = np.nonzero(theta < alpha0)[0] if last > 0 else np.zeros(0, dtype=int)
    th = theta[act]
    # Interval q with alpha[q] >= theta >= alpha[q + 1] (alpha decreasing).
    q = np.minimum(np.maximum(np.searchsorted(-alpha, -th, side="left") - 1, 0), last - 1)
    # x_2 on the interval as the cubic ((c3 u + c2) u + c1) u + c0 (the Hermite cubic of the
    # core, in power form: one polynomial per sample instead of four basis functions).
    xb0, xb1 = xb[q], xb[q + 1]
    sb0, sb1 = mb[q] * dg, mb[q + 1] * dg
    dx = xb1 - xb0
    c3 = sb0 + sb1 - 2.0 * dx
    c2 = 3.0 * dx - 2.0 * sb0 - sb1
    target = x20 - r0 * (alpha0 - th)
    big_x = np.minimum(np.maximum((target - xb0) / dx, 0.0), 1.0)
    u = np.minimum(np.maximum(hermite(big_x, 0.0, dx / sb0, 1.0, dx / sb1), 0.0), 1.0)
    # Newton from the O(h^4) start of the inverse cubic: three steps reach the core's root
    # (which stops below a 1e-6 step) to rounding; kept inside [0, 1].
    for _ in range(3):
        f = ((c3 * u + c2) * u + sb0) * u + xb0 - target
        d = (3.0 * c3 * u + 2.0 * c2) * u + sb0
        u = np.minimum(np.maximum(u - f / d, 0.0), 1.0)
    xa0 = xa[q]
    sa0, sa1 = ma[q] * dg, ma[q + 1] * dg
    da = xa[q + 1] - xa0
    a3 = sa0 + sa1 - 2.0 * da
    a2 = 3.0 * da - 2.0 * sa0 - sa1
    x1 = ((a3 * u + a2) * u + sa0) * u + xa0
    r1 = ((3.0 * a3 * u + 2.0 * a2) * u + sa0) / dg
    r2 = -((3.0 * c3 * u + 2.0 * c2) * u + sb0) / dg
    ext = np.maximum(x1 - x10 - l0, 0.0)
    torque[act] = k * ext * r1 / r2 * r0
    energy[act] = 0.5 * k * ext * ext
    return torque, energy


# --- rope generators (pulley_geometry.cpp, pulley.cpp, motorised*.cpp) -------------------------
MOUNT_ZERO = deg_to_rad(3.0)
ANCHOR_OFFSET = deg_to_rad(-60.0)
MAX_WRAP2 = deg_to_rad(330.0)
GUIDE_SPACING = 0.020
EPS = 1e-9
THETA_MAX = deg_to_rad(170.0)


def tangent(c1x, c1y, s1, c2x, c2y, s2):
    """calcTangent, vectorised: (p1x, p1y, p2x, p2y, wx, wy, length, ok)."""
    dx, dy = c2x - c1x, c2y - c1y
    d2 = dx * dx + dy * dy
    c = s1 - s2
    t2 = d2 - c * c
    ok = (d2 > EPS * EPS) & (t2 >= -EPS * EPS)
    dist = np.sqrt(d2)
    length = np.sqrt(np.maximum(0.0, t2))
    inv = 1.0 / dist
    ux, uy = inv * dx, inv * dy
    qc, hs = c * inv, length * inv
    nx, ny = qc * ux + hs * uy, qc * uy - hs * ux  # q u + h right(u)
    return c1x + s1 * nx, c1y + s1 * ny, c2x + s2 * nx, c2y + s2 * ny, -ny, nx, length, ok


def crosses(ax, ay, bx, by, wx, wy, cx, cy, radius):
    """segmentCrossesCircleFast, vectorised."""
    near = np.abs((cx - ax) * wy - (cy - ay) * wx) < radius
    abx, aby = bx - ax, by - ay
    len2 = abx * abx + aby * aby
    with np.errstate(divide="ignore", invalid="ignore"):
        s = np.where(len2 > 0.0, ((cx - ax) * abx + (cy - ay) * aby) / len2, 0.0)
    s = np.minimum(np.maximum(s, 0.0), 1.0)
    ox, oy = cx - (ax + s * abx), cy - (ay + s * aby)
    rr = radius - 1e-7
    return near & (ox * ox + oy * oy < rr * rr)


def wrap_two_pi(x):
    return np.mod(x, TWO_PI)


def wrap_pi(x):
    for _ in range(2):
        x = np.where(x <= -PI, x + TWO_PI, x)
        x = np.where(x > PI, x - TWO_PI, x)
    return x


class Rope:
    """RopeSolver: the per-set constants, then the rope at an array of angles."""

    def __init__(self, p, fixed_exit):
        self.r1, self.r2, self.r3 = p["r1"], p["r2"], p["r3"]
        self.alpha, self.R = p["alpha"], p["r_pulley"]
        R = self.R
        self.p3 = (-self.r2, self.r2 * math.tan(p["beta"]))
        if not fixed_exit:
            self.p4 = (self.p3[0], self.p3[1] - GUIDE_SPACING)
            self.leave3 = (self.p3[0] - R, self.p3[1])
            self.enter4 = (self.p4[0] - R, self.p4[1])
            self.exit_length = GUIDE_SPACING
            exit_ok = True
        else:
            self.p4 = (-self.r2, -self.r2 * math.tan(deg_to_rad(30.0)) - 2.0 * R)
            t = tangent(np.array(self.p3[0]), np.array(self.p3[1]), R, self.p4[0], self.p4[1], -R)
            exit_ok = bool(t[7])
            self.leave3, self.enter4 = (float(t[0]), float(t[1])), (float(t[2]), float(t[3]))
            self.exit_length = float(t[6])
        fb = tangent(np.array(0.0), np.array(0.0), self.r3, self.p3[0], self.p3[1], R)
        tb = tangent(np.array(self.r1), np.array(0.0), -R, 0.0, 0.0, self.r3)
        if not (exit_ok and fb[7] and tb[7]):
            raise ValueError("pulleys overlap")
        self.fb = [float(v) for v in fb[:7]]
        self.tb = [float(v) for v in tb[:7]]
        self.bar_local_dir = math.atan2(self.tb[5], self.tb[4])
        self.from_bar_dir = math.atan2(self.fb[5], self.fb[4])
        self.leave3_angle = math.atan2(self.leave3[1] - self.p3[1], self.leave3[0] - self.p3[0])
        ex, ey = self.enter4[0] - self.leave3[0], self.enter4[1] - self.leave3[1]
        el = math.hypot(ex, ey)
        self.exit_dir = (ex / el, ey / el) if el > 0 else (0.0, -1.0)
        self.fb_hits_p4 = bool(crosses(self.fb[0], self.fb[1], self.fb[2], self.fb[3], self.fb[4],
                                       self.fb[5], self.p4[0], self.p4[1], R))

    def at(self, theta):
        """(length, moment arm, on_bar, exit length, valid) at each angle."""
        R = self.R
        psi2 = theta - self.alpha + MOUNT_ZERO
        c, s = np.cos(psi2), np.sin(psi2)
        p2x, p2y = self.r1 * c, self.r1 * s
        dir_to_bar = psi2 + self.bar_local_dir
        bar_wrap = wrap_pi(self.from_bar_dir - dir_to_bar)
        on_bar = bar_wrap > 0.0
        # phase I: turn the pulley-2-to-bar tangent with the arm
        tb = self.tb
        l2x, l2y = c * tb[0] - s * tb[1], s * tb[0] + c * tb[1]
        wx, wy = c * tb[4] - s * tb[5], s * tb[4] + c * tb[5]
        arm_i = l2x * wy - l2y * wx
        len_i = tb[6] + self.r3 * bar_wrap + self.fb[6]
        # phase II: straight from pulley 2 to pulley 3
        d = tangent(p2x, p2y, -R, self.p3[0], self.p3[1], R)
        arm_ii = d[0] * d[5] - d[1] * d[4]
        dir_ii = np.arctan2(d[5], d[4])
        bad_ii = ~d[7] | crosses(d[0], d[1], d[2], d[3], d[4], d[5], 0.0, 0.0, self.r3)
        bad_ii |= crosses(d[0], d[1], d[2], d[3], d[4], d[5], self.p4[0], self.p4[1], R)
        arm = np.where(on_bar, arm_i, arm_ii)
        length = np.where(on_bar, len_i, d[6])
        dir_leave2 = np.where(on_bar, dir_to_bar, dir_ii)
        dir_enter3 = np.where(on_bar, self.from_bar_dir, dir_ii)
        wrap2 = wrap_two_pi(psi2 + ANCHOR_OFFSET - dir_leave2 - 0.5 * PI)
        length = length + R * wrap2
        wrap3 = wrap_two_pi(self.leave3_angle - (dir_enter3 - 0.5 * PI))
        length = length + R * wrap3 + self.exit_length
        bad = np.where(on_bar, self.fb_hits_p4, bad_ii) | (wrap2 > MAX_WRAP2)
        bad |= crosses(self.leave3[0], self.leave3[1], self.enter4[0], self.enter4[1],
                       self.exit_dir[0], self.exit_dir[1], p2x, p2y, R)
        return length, arm, on_bar, ~bad


def rope_curve(rope, theta, stiffness, length_ref, offset, travel_max):
    """calcRopeCurve."""
    length, arm, _, ok = rope.at(theta)
    if not ok.all():
        raise ValueError("no rope path at some angle")
    ext = np.maximum(0.0, length - length_ref + offset)
    if (ext > travel_max).any():
        raise ValueError("the spring group would pass its travel")
    return stiffness * ext * arm, 0.5 * stiffness * ext * ext


def pulley_curve(p, theta):
    rope = Rope(p, fixed_exit=False)
    ref = rope.at(np.array([THETA_MAX]))[0][0]
    return rope_curve(rope, theta, p["k"], ref, p["li"], p["travel_max"])


def motorised_curve(p, theta):
    rope = Rope(p, fixed_exit=True)
    K, tau_low = p["k"], p["tau_low"]
    fd_h = 1e-7

    def g(t):  # L_exo' - K L_exo^3 / tau, as motorised_setting.cpp (arm -1 where invalid)
        length, arm, _, ok = rope.at(np.concatenate([t, t + fd_h, t - fd_h]))
        arm = np.where(ok, arm, -1.0)
        m, up, dn = np.split(arm, 3)
        return (up - dn) / (2.0 * fd_h) - K * m * m * m / tau_low

    step = deg_to_rad(2.0)
    n = int(THETA_MAX / step)
    ks = np.arange(n + 1)
    _, arm, on_bar, ok = rope.at(ks * step)
    if not ok.all():
        raise ValueError("no rope path on the 2 deg scan")
    k_max = int(np.argmax(arm))
    if arm[k_max] <= 0.0:
        raise ValueError("no positive force arm")
    # Scan down from k_max - 1 while the rope is off the bar at k - 1: first k with g > 0.
    kk = np.arange(k_max - 1, 0, -1)
    off = ~on_bar[kk - 1]
    kk = kk[: int(np.argmin(off)) if not off.all() else kk.size]
    pos = np.nonzero(g(kk * step) > 0.0)[0]
    if pos.size == 0:
        raise ValueError("the low level has no torque peak")
    lo, hi = kk[pos[0]] * step, k_max * step
    # The root of g on [lo, hi] to 1e-10 rad: 256 points a round instead of one (vectorised).
    while hi - lo > 1e-10:
        t = np.linspace(lo, hi, 258)[1:-1]
        gt = g(t)
        first_neg = np.nonzero(~(gt > 0.0))[0]
        j = int(first_neg[0]) if first_neg.size else t.size
        lo, hi = (t[j - 1] if j > 0 else lo), (t[j] if j < t.size else hi)
    theta_ref = 0.5 * (lo + hi)
    length_ref, arm_ref, _, _ = rope.at(np.array([theta_ref]))
    length_ref, arm_ref = float(length_ref[0]), float(arm_ref[0])
    inner = rope.exit_length
    low_nut = tau_low / (arm_ref * K) - p["l0"] - inner
    level = int(round(p["level"]))
    if level == 0:
        return rope_curve(rope, theta, 0.0, length_ref, 0.0, p["travel_max"])
    nut = low_nut + 0.006 * (level - 1)
    return rope_curve(rope, theta, K, length_ref, nut + p["l0"] + inner, p["travel_max"])


# --- the wearer's load (arm_load.cpp, segment_tables.cpp) ---------------------------------------
GRAVITY = 9.81
WINTER = [(0.028, 0.436, 0.186), (0.016, 0.430, 0.146), (0.006, 0.506, 0.108)]  # m, com, length


def load_curve(height, mass, elbow, tool, theta):
    (mu, cu, lu), (mf, cf, lf), (mh, ch, lh) = WINTER
    ua_m, ua_l = mu * mass, lu * height
    fa_m, fa_l = mf * mass, lf * height
    hd_m, hd_l = mh * mass, lh * height
    ua_c, fa_c, hd_c = cu * ua_l, cf * fa_l, ch * hd_l
    upper = ua_m * ua_c + (fa_m + hd_m) * ua_l
    distal = fa_m * fa_c + hd_m * (fa_l + hd_c)
    if tool > 0.0:
        s = ua_l + fa_l + hd_c
        upper += tool * ua_l
        distal += tool * (s - ua_l)
    return GRAVITY * (upper * np.sin(theta) + distal * np.sin(theta + elbow))


# --- the comparison ---------------------------------------------------------------------------
LOAD_ARGS = ["--height", "1.75", "--weight", "70", "--elbow-deg", "30", "--tool-kg", "1"]
CASES = [
    # name, how NumPy computes it, CLI arguments, C++ benchmark, target
    ("spring_cam", lambda th: spring_cam_curve(preset_params("spring_cam"), th),
     ["curve", "--preset", "spring_cam"], "BM_SideBySideSpringCam", ("ratio", 5.0)),
    ("pulley_hit_pose", lambda th: pulley_curve(preset_params("pulley_hit_pose"), th),
     ["curve", "--preset", "pulley_hit_pose"], "BM_SideBySidePulley", ("us", 60.0)),
    ("motorised_hit_sase", lambda th: motorised_curve(preset_params("motorised_hit_sase"), th),
     ["curve", "--preset", "motorised_hit_sase"], "BM_SideBySideMotorised", ("us", 100.0)),
    ("load", lambda th: (load_curve(1.75, 70.0, deg_to_rad(30.0), 1.0, th), None),
     ["load"] + LOAD_ARGS, "BM_SideBySideLoad", ("ratio", 5.0)),
]


def read_cli_csv(cli, args):
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "out.csv")
        subprocess.run([cli] + args + ["--step-deg", "0.1", "--csv", path], check=True,
                       stdout=subprocess.DEVNULL)
        with open(path, newline="", encoding="utf-8") as f:
            rows = list(csv.DictReader(f))
    torque = np.array([float(r["torque_Nm"]) for r in rows])
    energy = np.array([float(r["energy_J"]) for r in rows]) if "energy_J" in rows[0] else None
    return torque, energy


def rel_error(mine, theirs):
    return float(np.max(np.abs(mine - theirs)) / max(np.max(np.abs(theirs)), 1e-300))


def time_numpy(fn, theta, repetitions):
    """Median over `repetitions` of the mean CPU time of one call (us), each run >= 0.2 s."""
    timer = timeit.Timer(lambda: fn(theta), timer=time.process_time)
    number, _ = timer.autorange()
    runs = timer.repeat(repeat=repetitions, number=number)
    return statistics.median(runs) / number * 1e6


def time_cpp(bench, repetitions):
    """Median CPU time (us) of each BM_SideBySide* benchmark."""
    out = subprocess.run([bench, "--benchmark_filter=SideBySide",
                          "--benchmark_repetitions=%d" % repetitions,
                          "--benchmark_report_aggregates_only=true", "--benchmark_format=json"],
                         check=True, capture_output=True, text=True).stdout
    medians = {}
    for b in json.loads(out)["benchmarks"]:
        if b.get("aggregate_name") == "median":
            scale = {"ns": 1e-3, "us": 1.0, "ms": 1e3}[b["time_unit"]]
            medians[b["run_name"]] = b["cpu_time"] * scale
    return medians


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--cli", required=True, help="exostudio-cli")
    ap.add_argument("--bench", help="exo_bench (Google Benchmark, with bench_side_by_side.cpp)")
    ap.add_argument("--repetitions", type=int, default=5)
    ap.add_argument("--check-only", action="store_true", help="check the numbers, no timing")
    a = ap.parse_args()
    if not a.check_only and not a.bench:
        ap.error("--bench is needed unless --check-only")

    theta = angle_grid(deg_to_rad(0.1), PI)
    ok = True
    errors = {}
    for name, fn, cli_args, _, _ in CASES:
        torque, energy = fn(theta)
        ref_torque, ref_energy = read_cli_csv(a.cli, cli_args)
        err = rel_error(torque, ref_torque)
        if energy is not None:
            err = max(err, rel_error(energy, ref_energy))
        errors[name] = err
        if not (err <= TOL and torque.size == ref_torque.size == 1801):
            ok = False
        print("check %-19s %d samples, max |numpy - c++| / max |c++| = %.2e (limit %.0e)%s"
              % (name, torque.size, err, TOL, "" if err <= TOL else "  FAILED"))
    if a.check_only:
        return 0 if ok else 1

    print("load average: %.2f %.2f %.2f" % os.getloadavg())
    cpp = time_cpp(a.bench, a.repetitions)
    print("\n%-19s %10s %10s %8s  %-16s %s" % ("curve (1801)", "C++ us", "NumPy us", "ratio",
                                               "target", "result"))
    for name, fn, _, bench_name, (kind, value) in CASES:
        t_np = time_numpy(fn, theta, a.repetitions)
        t_cpp = cpp[bench_name]
        ratio = t_np / t_cpp
        if kind == "ratio":
            target, passed = ">= %gx NumPy" % value, ratio >= value
        else:
            target, passed = "<= %g us" % value, t_cpp <= value
        ok &= passed and errors[name] <= TOL
        print("%-19s %10.1f %10.1f %7.1fx  %-16s %s" % (name, t_cpp, t_np, ratio, target,
                                                        "pass" if passed else "FAIL"))
    print("(CPU time per curve, medians of %d repetitions; load average now %.2f %.2f %.2f)"
          % ((a.repetitions,) + os.getloadavg()))
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
