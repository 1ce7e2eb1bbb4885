"""Benchmark: batched closed-form IK (all eight branches) against iterative and Rust OPW solvers.

Run: python benchmarks/bench_ik.py [--robot irb1400] [-n 100000] [--dls-sample 300]
Rates are per CPU second of this process (one core; wall time is printed too: on a shared
machine it also counts the time other processes hold the core). Ratios use CPU time.
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time

import numpy as np

from compiler.robot import pinmodel
from compiler.robot.description import get_robot


def timed(fn, runs: int):
    """(median wall s, median CPU s, last result) of `runs` calls."""
    walls, cpus, result = [], [], None
    for _ in range(runs):
        w, c = time.perf_counter(), time.process_time()
        result = fn()
        walls.append(time.perf_counter() - w)
        cpus.append(time.process_time() - c)
    return statistics.median(walls), statistics.median(cpus), result


def dls_ik(model, data, frame, target, q_start, lo, hi, damping=5e-2, tol=1e-10, max_iter=300):
    """Damped least squares on the flange frame error (pinocchio log6), from q_start."""
    import pinocchio as pin

    q = q_start.copy()
    eye = np.eye(6)
    for _ in range(max_iter):
        pin.framesForwardKinematics(model, data, q)
        err = pin.log6(data.oMf[frame].actInv(target)).vector
        if np.linalg.norm(err) < tol:
            return q, True
        J = pin.computeFrameJacobian(model, data, q, frame, pin.ReferenceFrame.LOCAL)
        dq = J.T @ np.linalg.solve(J @ J.T + damping**2 * eye, err)
        q = np.clip(q + dq, lo, hi)
    return q, False


def random_poses(robot, n: int, seed: int = 2024):
    """(joints, flange poses) of n uniform in-limit joint vectors: reachable by construction."""
    rng = np.random.default_rng(seed)
    lo, hi = robot.joint_limits.T
    q_true = rng.uniform(lo, hi, size=(n, 6))
    return q_true, robot.fk(q_true)


def closed_form(robot, poses, runs: int):
    """(median wall s, median CPU s, solutions) of the batched closed-form IK, all 8 branches, one core."""
    robot.ik(poses[:1000])  # warm-up
    return timed(lambda: robot.ik(poses), runs)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--robot", default="irb1400")
    parser.add_argument("-n", type=int, default=100_000, help="poses (default 100000)")
    parser.add_argument("--runs", type=int, default=5, help="timed runs, median reported (default 5)")
    parser.add_argument("--dls-sample", type=int, default=300, help="poses for the iterative solver (default 300)")
    args = parser.parse_args(argv)

    robot = get_robot(args.robot)
    lo, hi = robot.joint_limits.T
    q_true, poses = random_poses(robot, args.n)
    print(f"robot {robot.name}, {args.n} random reachable poses (FK of uniform in-limit joints), "
          f"numpy {np.__version__}")

    wall, cpu, Q = closed_form(robot, poses, args.runs)
    found = ~np.isnan(Q[..., 0])
    rate = args.n / cpu
    print(f"closed form, all 8 branches + limits: median {cpu * 1e3:.1f} ms CPU ({wall * 1e3:.1f} ms wall) "
          f"-> {rate:,.0f} poses/s; {found.sum() / args.n:.2f} solutions/pose inside the limits")
    buffer = np.empty_like(Q)
    wall_out, cpu_out, _ = timed(lambda: robot.ik(poses, out=buffer), args.runs)
    print(f"closed form into a reused out= buffer: median {cpu_out * 1e3:.1f} ms CPU ({wall_out * 1e3:.1f} ms wall) "
          f"-> {args.n / cpu_out:,.0f} poses/s (first writes to fresh memory are slow on this VM)")

    # pinocchio damped least squares from one start for every pose, on a subsample
    model, frame = pinmodel.build_model(robot)
    data = model.createData()
    import pinocchio as pin

    m = min(args.dls_sample, args.n)
    q_start = np.clip(np.array([0.0, 0.0, 0.0, 0.0, 0.5, 0.0]), lo, hi)  # zeros, off the wrist singularity
    targets = [pin.SE3(T[:3, :3].copy(), T[:3, 3].copy()) for T in poses[:m]]
    w0, c0 = time.perf_counter(), time.process_time()
    converged = 0
    for target in targets:
        _, ok = dls_ik(model, data, frame, target, q_start, lo, hi)
        converged += ok
    dls_wall, dls_cpu = time.perf_counter() - w0, time.process_time() - c0
    dls_rate = m / dls_cpu
    print(f"pinocchio DLS (1 solution/pose, start {np.round(q_start, 2).tolist()}, damping 0.05, tol 1e-10, "
          f"<= 300 iterations), subsample of {m}: {dls_cpu:.2f} s CPU -> {dls_rate:,.0f} poses/s, "
          f"extrapolated to {args.n} poses: {args.n / dls_rate:.0f} s; converged {converged}/{m}")
    print(f"ratio closed form / DLS: {rate / dls_rate:,.0f}x (and the closed form returns all 8 branches)")

    try:
        from py_opw_kinematics import KinematicModel, Robot as OpwRobot
        from scipy.spatial.transform import RigidTransform
    except ImportError:
        print("py-opw-kinematics not installed (pip install py-opw-kinematics): skipped")
        return 0
    g = robot.geometry
    kin_model = KinematicModel(
        a1=g.a1, a2=g.a2, b=g.b, c1=g.c1, c2=g.c2, c3=g.c3, c4=g.c4,
        offsets=tuple(float(v) for v in robot.joint_offsets - np.array([0, 0, np.pi / 2, 0, 0, 0])),
        flip_axes=tuple(bool(s < 0) for s in robot.joint_signs),
    )
    opw = OpwRobot(kin_model, degrees=False)
    T_opw = opw.batch_forward(q_true[:200]).as_matrix()
    X = np.linalg.inv(poses[0]) @ T_opw[0]  # its end frame in our flange frame
    if np.abs(poses[:200] @ X - T_opw).max() > 1e-9:
        print("py-opw-kinematics: its joint convention for this robot differs from ours: skipped")
        return 0
    opw_poses = RigidTransform.from_matrix(poses @ X)
    opw.reach(RigidTransform.from_matrix(poses[:1000] @ X), joint_limits=robot.joint_limits, threads=1)
    wall_r, cpu_r, reach = timed(lambda: opw.reach(opw_poses, joint_limits=robot.joint_limits, threads=1), args.runs)
    print(f"py-opw-kinematics reach() (8 branches, limit margins, sigma_min; 1 thread): median "
          f"{cpu_r * 1e3:.1f} ms CPU ({wall_r * 1e3:.1f} ms wall) -> {args.n / cpu_r:,.0f} poses/s; "
          f"ratio closed form / reach: {cpu_r / cpu:.2f}x")
    wall_b, cpu_b, _ = timed(lambda: opw.batch_inverse(opw_poses), max(1, args.runs // 2))
    print(f"py-opw-kinematics batch_inverse() (ranked solutions): median {cpu_b * 1e3:.1f} ms CPU -> "
          f"{args.n / cpu_b:,.0f} poses/s; ratio closed form / batch_inverse: {cpu_b / cpu:.2f}x")
    # agreement: every in-limit solution of ours is among theirs, modulo whole turns
    theirs = reach.joints[: min(2000, args.n)]
    ours = Q[: len(theirs)]
    diff = np.abs((ours[:, :, None, :] - theirs[:, None, :, :] + np.pi) % (2 * np.pi) - np.pi).max(axis=-1)
    matched = np.nanmin(np.where(np.isnan(diff), np.inf, diff), axis=2) < 1e-8
    ok = ~np.isnan(ours[..., 0])
    print(f"agreement on {len(theirs)} poses: {matched[ok].mean() * 100:.2f} % of our solutions "
          "found by py-opw-kinematics")
    return 0


if __name__ == "__main__":
    sys.exit(main())
