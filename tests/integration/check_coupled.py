#!/usr/bin/env python3
"""Physics checks on cpmFoam runs (standard library only).

  check_coupled.py ergun DP_FILE --U U --d D --eps-s E --L L [--rho R --mu M] [--rtol 0.05]
      last pressure drop of postProcessing/pressureDrop.dat vs the Ergun
      equation for superficial velocity U through a bed of length L.
  check_coupled.py weight DP_FILE --mass M --area A [--from T] [--rtol 0.03] [--sigmas K --block B]
      time-averaged pressure drop (t >= T) vs the bed weight M g / A; with
      --sigmas the tolerance is at least K standard errors of the average,
      estimated from the scatter of B-second block means.
  check_coupled.py compare DP_A DP_B [--from T] [--rtol 0.03]
      time-averaged pressure drops of two runs agree.
  check_coupled.py count DP_FILE
      the particle count (last column) never changes.
  check_coupled.py terminal LIGGGHTS_LOG --column vz --d D --rho-p RP [--rho R --mu M]
                   [--from STEP] [--rtol 0.02]
      the settling velocity reaches the terminal velocity of the Gidaspow
      (Wen-Yu, eps_f -> 1) drag law: m g = K(u) u.
  check_coupled.py continuity LOG [--below 1e-6]
      the time-step continuity errors (sum local) stay below the bound.
  check_coupled.py thermo-steps LIGGGHTS_LOG --every N --last S [--first F]
      the coupled run's LIGGGHTS thermo rows: step 0, the first coupling
      step F, then every multiple of N up to S and S itself, each once (the
      open-ended run of liggghtsInProcess keeps the script's output schedule).
"""
import argparse
import sys

from cpm_logs import thermo_column, thermo_rows

G = 9.81


def fail(msg):
    sys.exit("check_coupled.py: FAILED: " + msg)


def read_dp(path):
    rows = []
    with open(path) as f:
        for line in f:
            if line.startswith("#") or not line.strip():
                continue
            rows.append([float(x) for x in line.split()])
    if not rows:
        fail(f"no data in {path}")
    return rows


def mean_dp(path, t0):
    rows = [r for r in read_dp(path) if r[0] >= t0]
    if not rows:
        fail(f"no rows with t >= {t0} in {path}")
    return sum(r[1] for r in rows) / len(rows), len(rows)


def check_relative(what, rel, rtol):
    """Prints the comparison and fails when rel > rtol."""
    print(f"{what}: relative difference {rel:.3%}")
    if rel > rtol:
        fail(f"{rel:.3%} > {rtol:.1%}")
    print("check_coupled.py: OK")


def ergun(args):
    es, ef = args.eps_s, 1 - args.eps_s
    per_length = (150 * es ** 2 * args.mu * args.U / (ef ** 3 * args.d ** 2)
                  + 1.75 * args.rho * es * args.U ** 2 / (ef ** 3 * args.d))
    expected = per_length * args.L
    got = read_dp(args.dp)[-1][1]
    check_relative(f"pressure drop {got:.5g} Pa vs Ergun {expected:.5g} Pa (U = {args.U} m/s)",
                   abs(got - expected) / expected, args.rtol)


def koch_hill(args):
    """A fixed bed under Koch & Hill's (2001) drag, in the form CFDEM uses
    (Re on the diameter, F = F0 + 0.5 F3 Re): the gas's eps_f dp/dz =
    beta u_int with u_int = U/eps_f gives dp/dz = 18 mu phi F U / d^2,
    Re = rho U d / mu (phi = eps_s >= 0.4: F0 = 10 phi / eps_f^3, the
    Carman-Kozeny limit)."""
    phi, ef = args.eps_s, 1 - args.eps_s
    if phi < 0.4:
        fail("koch-hill: this reference is written for eps_s >= 0.4")
    re = args.rho * args.U * args.d / args.mu
    f = 10 * phi / ef ** 3 + 0.5 * (0.0673 + 0.212 * phi + 0.0232 / ef ** 5) * re
    expected = 18 * args.mu * phi * f * args.U / args.d ** 2 * args.L
    got = read_dp(args.dp)[-1][1]
    check_relative(f"pressure drop {got:.5g} Pa vs Koch-Hill {expected:.5g} Pa (U = {args.U} m/s, Re = {re:.3g})",
                   abs(got - expected) / expected, args.rtol)


def pressure_force(args):
    """gradPForce on a fixed bed filling the column: the particles' explicit
    forces add up to -V_s grad p = V_s dp / L (V_s their volume), the pressure
    drop from postProcessing/pressureDrop.dat, the sum from a thermo column
    (compute reduce sum of f_dragforce[3])."""
    dp = read_dp(args.dp)[-1][1]
    expected = args.volume * dp / args.L
    got = thermo_column(args.log, args.column)[-1]
    check_relative(f"sum of the explicit forces {got:.5g} N vs V_s dp/L {expected:.5g} N",
                   abs(got - expected) / expected, args.rtol)


def block_error(path, t0, block):
    """Standard error of the time average (t >= t0) from the scatter of its
    means over blocks of `block` seconds (a bubbling bed's pressure drop is
    correlated over a bubble period, so single rows would understate it)."""
    rows = [r for r in read_dp(path) if r[0] >= t0]
    blocks = {}
    for r in rows:
        blocks.setdefault(int((r[0] - t0) / block), []).append(r[1])
    means = [sum(v) / len(v) for v in blocks.values() if len(v) > 1]
    if len(means) < 3:
        fail(f"fewer than 3 blocks of {block} s after t = {t0} in {path}")
    m = sum(means) / len(means)
    return (sum((x - m) ** 2 for x in means) / (len(means) - 1) / len(means)) ** 0.5


def weight(args):
    dp, n = mean_dp(args.dp, args.t0)
    expected = args.mass * G / args.area
    rtol = args.rtol
    if args.sigmas:
        se = block_error(args.dp, args.t0, args.block) / expected
        print(f"standard error of the average from {args.block} s blocks: {se:.2%} of the weight; "
              f"tolerance max({args.rtol:.0%}, {args.sigmas} x {se:.2%})")
        rtol = max(rtol, args.sigmas * se)
    check_relative(f"time-averaged pressure drop {dp:.5g} Pa over {n} steps vs bed weight/area {expected:.5g} Pa",
                   abs(dp - expected) / expected, rtol)


def compare(args):
    a, na = mean_dp(args.dp, args.t0)
    b, nb = mean_dp(args.other, args.t0)
    check_relative(f"time-averaged pressure drops {a:.5g} Pa and {b:.5g} Pa", abs(a - b) / max(abs(a), abs(b)),
                   args.rtol)


def count(args):
    rows = read_dp(args.dp)
    counts = {r[-1] for r in rows}
    print(f"particle count over {len(rows)} steps: {sorted(counts)}")
    if len(counts) != 1:
        fail("the particle count changed")
    print("check_coupled.py: OK")


def terminal_velocity(d, rho_p, rho, mu, buoyancy=False):
    """m g = V 0.75 Cd rho u^2 / d (Wen-Yu at eps_f = 1), Cd from Re = rho u d / mu;
    with buoyancy the weight is the buoyant one, V (rho_p - rho) g."""
    def residual(u):
        re = rho * u * d / mu
        cd = 24 / re * (1 + 0.15 * re ** 0.687) if re < 1000 else 0.44
        return 0.75 * cd * rho * u * u / d - (rho_p - (rho if buoyancy else 0.0)) * G
    lo, hi = 1e-9, 100.0
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if residual(mid) > 0:
            hi = mid
        else:
            lo = mid
    return 0.5 * (lo + hi)


def terminal(args):
    expected = terminal_velocity(args.d, args.rho_p, args.rho, args.mu, args.buoyancy)
    got = abs(thermo_column(args.log, args.column, args.first_step)[-1])
    check_relative(f"settling velocity {got:.5g} m/s vs terminal velocity {expected:.5g} m/s",
                   abs(got - expected) / expected, args.rtol)


def continuity(args):
    worst, n = 0.0, 0
    with open(args.log) as f:
        for line in f:
            if line.startswith("time step continuity errors"):
                worst = max(worst, abs(float(line.split("sum local =")[1].split(",")[0])))
                n += 1
    if n == 0:
        fail(f"no continuity error lines in {args.log}")
    print(f"largest time-step continuity error (sum local): {worst:.3e}; bound {args.below:g}")
    if worst > args.below:
        fail("continuity error too large")
    print("check_coupled.py: OK")


def thermo_steps(args):
    steps = [int(r["Step"]) for r in thermo_rows(args.log)]
    # step 0, the first coupling step, the script's multiples of N, and the
    # last step's row, as at the end of any LIGGGHTS run
    expected = sorted({0, args.first, args.last} | set(range(args.every, args.last + 1, args.every)))
    print(f"thermo rows at steps {steps[:6]}{' ...' if len(steps) > 6 else ''} ({len(steps)} rows); "
          f"expected {expected[:6]}{' ...' if len(expected) > 6 else ''} ({len(expected)} rows)")
    if steps != expected:
        fail("the thermo rows are not at the script's steps")
    print("check_coupled.py: OK")


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = p.add_subparsers(dest="mode", required=True)
    fluid = argparse.ArgumentParser(add_help=False)
    fluid.add_argument("--rho", type=float, default=1.2)
    fluid.add_argument("--mu", type=float, default=1.8e-5)
    e = sub.add_parser("ergun", parents=[fluid])
    e.add_argument("dp")
    for k in ("--U", "--d", "--eps-s", "--L"):
        e.add_argument(k, type=float, required=True)
    e.add_argument("--rtol", type=float, default=0.05)
    kh = sub.add_parser("koch-hill", parents=[fluid])
    kh.add_argument("dp")
    for k in ("--U", "--d", "--eps-s", "--L"):
        kh.add_argument(k, type=float, required=True)
    kh.add_argument("--rtol", type=float, default=0.05)
    pf = sub.add_parser("pressure-force")
    pf.add_argument("dp")
    pf.add_argument("log")
    pf.add_argument("--column", default="fdrag")   # LIGGGHTS heads c_fdrag as fdrag
    pf.add_argument("--volume", type=float, required=True)
    pf.add_argument("--L", type=float, required=True)
    pf.add_argument("--rtol", type=float, default=0.05)
    w = sub.add_parser("weight")
    w.add_argument("dp")
    w.add_argument("--mass", type=float, required=True)
    w.add_argument("--area", type=float, required=True)
    w.add_argument("--from", dest="t0", type=float, default=0)
    w.add_argument("--rtol", type=float, default=0.03)
    w.add_argument("--sigmas", type=float, default=0, help="widen rtol to this many block standard errors")
    w.add_argument("--block", type=float, default=0.1, help="block length [s] for the standard error")
    c = sub.add_parser("compare")
    c.add_argument("dp")
    c.add_argument("other")
    c.add_argument("--from", dest="t0", type=float, default=0)
    c.add_argument("--rtol", type=float, default=0.03)
    n = sub.add_parser("count")
    n.add_argument("dp")
    t = sub.add_parser("terminal", parents=[fluid])
    t.add_argument("log")
    t.add_argument("--column", default="vz")
    t.add_argument("--d", type=float, required=True)
    t.add_argument("--rho-p", type=float, required=True)
    t.add_argument("--from", dest="first_step", type=float, default=0)
    t.add_argument("--rtol", type=float, default=0.02)
    t.add_argument("--buoyancy", action="store_true", help="the buoyant weight V (rho_p - rho) g (Archimedes)")
    q = sub.add_parser("continuity")
    q.add_argument("log")
    q.add_argument("--below", type=float, default=1e-6)
    s = sub.add_parser("thermo-steps")
    s.add_argument("log")
    s.add_argument("--every", type=int, required=True)
    s.add_argument("--last", type=int, required=True)
    s.add_argument("--first", type=int, default=1)
    args = p.parse_args()
    {"ergun": ergun, "koch-hill": koch_hill, "pressure-force": pressure_force, "weight": weight, "compare": compare, "count": count, "terminal": terminal,
     "continuity": continuity, "thermo-steps": thermo_steps}[args.mode](args)


if __name__ == "__main__":
    main()
