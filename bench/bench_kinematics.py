"""Speed and accuracy figures of rapidlint.kinematics; prints, asserts nothing.

Run:  python bench/bench_kinematics.py [--targets N] [--robots id,id,...] [--no-urdf]

Per robot, over N random reachable targets (forward kinematics of uniform joint
values inside the working range):

* median time of ``opw.inverse`` (8 branches), of ``targets.solve_target``
  (IK + turn variants + confdata + limit checks + configuration match; budget
  100 µs per target), of ``opw.forward`` and of the pinocchio FK;
* largest OPW-vs-pinocchio FK difference and largest IK residual;
* with shared/robots beside the repository: largest FK difference against the
  reference URDF (loaded with pinocchio, passive joints locked).
"""

from __future__ import annotations

import argparse
import random
import statistics
import sys
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))

from rapidlint.kinematics import frames as F  # noqa: E402
from rapidlint.kinematics import opw  # noqa: E402
from rapidlint.kinematics.confdata import confdata_of  # noqa: E402
from rapidlint.kinematics.models import list_robots, load_robot  # noqa: E402
from rapidlint.kinematics.targets import TargetStatus, solve_target  # noqa: E402

SHARED_ROBOTS = REPO.parent / "shared" / "robots"
DEFAULT_ROBOTS = "irb1660id_4_155,irb2400_10_155,irb4600_40_255,irb6700_200_260,irb120_3_58"


def _median_us(fn, args_list) -> float:
    times = []
    clock = time.perf_counter_ns
    for args in args_list:
        t0 = clock()
        fn(*args)
        times.append(clock() - t0)
    return statistics.median(times) / 1000.0


def _urdf_error(model, joint_sets) -> tuple[float, float] | None:
    from rapidlint.kinematics.pinocchio_model import urdf_tool0_error

    path = SHARED_ROBOTS / (model.reference_urdf or "")
    if not model.reference_urdf or not path.is_file():
        return None
    return urdf_tool0_error(model, path, joint_sets)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--targets", type=int, default=3000)
    ap.add_argument("--robots", default=DEFAULT_ROBOTS, help="comma-separated ids, or 'all'")
    ap.add_argument("--no-urdf", action="store_true", help="skip the URDF comparison")
    args = ap.parse_args()
    ids = [m.id for m in list_robots()] if args.robots == "all" else args.robots.split(",")

    try:
        from rapidlint.kinematics import pinocchio_model as P
    except ImportError:
        P = None  # noqa: N806
    rng = random.Random(1)
    print(f"{args.targets} random reachable targets per robot; times are medians per call (µs)")
    header = f"{'robot':<18}{'IK':>7}{'solve':>8}{'FK':>7}{'FK pin':>8}  {'pin-vs-OPW mm/deg':>20}  {'IK resid mm/deg':>18}  {'vs URDF mm/deg':>18}"
    print(header)
    for rid in ids:
        model = load_robot(rid)
        joint_sets = [tuple(rng.uniform(lim.lower, lim.upper) for lim in model.joint_limits) for _ in range(args.targets)]
        poses = [opw.forward(model, j) for j in joint_sets]
        confs = [confdata_of(model, j) for j in joint_sets]
        t_ik = _median_us(opw.inverse, [(model, p) for p in poses])
        t_solve = _median_us(solve_target, [(model, p, c, j) for p, c, j in zip(poses, confs, joint_sets, strict=True)])
        t_fk = _median_us(opw.forward, [(model, j) for j in joint_sets])
        bad = sum(
            solve_target(model, p, c, j).status is not TargetStatus.ok
            for p, c, j in zip(poses, confs, joint_sets, strict=True)
        )
        ik_resid = (0.0, 0.0)
        for p in poses[:500]:
            for s in opw.inverse(model, p):
                d, a = F.pose_distance(opw.forward(model, s.joints), p)
                ik_resid = (max(ik_resid[0], d), max(ik_resid[1], a))
        if P is not None:
            P.fk_pinocchio(model, joint_sets[0])  # build and cache the model outside the timing
            t_pin = f"{_median_us(P.fk_pinocchio, [(model, j) for j in joint_sets]):8.1f}"
            pv = (0.0, 0.0)
            for j in joint_sets[:500]:
                d, a = F.pose_distance(opw.forward(model, j), P.fk_pinocchio(model, j))
                pv = (max(pv[0], d), max(pv[1], a))
            pin_err = f"{pv[0]:.1e}/{pv[1]:.1e}"
            urdf = None if args.no_urdf else _urdf_error(model, joint_sets[:500])
            urdf_err = "n/a" if urdf is None else f"{urdf[0]:.1e}/{urdf[1]:.1e}"
        else:
            t_pin, pin_err, urdf_err = "     n/a", "n/a", "n/a"
        print(
            f"{rid:<18}{t_ik:7.1f}{t_solve:8.1f}{t_fk:7.1f}{t_pin}  {pin_err:>20}  "
            f"{ik_resid[0]:.1e}/{ik_resid[1]:.1e}  {urdf_err:>18}" + (f"  ({bad} not ok!)" if bad else "")
        )
    print("budget: solve (IK + confdata + limit checks) < 100 µs per target")


if __name__ == "__main__":
    main()
