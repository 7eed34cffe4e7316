"""One call per robtarget for the execution tier: IK, turn variants, limits and configuration.

:func:`solve_target` answers, for a tool0 pose in the robot base frame:

* can the robot reach it at all (else: by how many mm it is out of reach,
  ABB event 50050 "Position outside reach");
* is there a joint solution inside the working range (else: which axes are
  out of range and by how much, for the least-violating solution — 50027 /
  50050 with the axis named);
* with a configuration check (ConfJ/ConfL \\On): the in-limit solution with
  exactly the programmed ``confdata``; without (\\Off): the in-limit
  solution nearest to the current joints.

It does the least work that answers this (no enumeration of every turn
variant on the normal path) to stay well inside the 100 µs per target budget;
:func:`all_candidates` lists every in-limit variant when a report needs them.
The move semantics (when a configuration mismatch is an error) belong to the
interpreter; this module only reports.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from enum import Enum

from rapidlint.kinematics.confdata import (
    TURN_AXES,
    ConfData,
    axis_distance,
    fit_conf,
    limit_excess,
    nearest_turns,
    quadrant,
    turn_variants,
)
from rapidlint.kinematics.frames import Pose
from rapidlint.kinematics.models import RobotModel
from rapidlint.kinematics.opw import Joints, Solution, inverse


class TargetStatus(str, Enum):
    ok = "ok"
    out_of_reach = "out_of_reach"  # no IK branch reaches the pose
    joint_limits = "joint_limits"  # reachable, but every solution leaves some axis range
    conf_mismatch = "conf_mismatch"  # in-limit solutions exist, none with the programmed confdata


@dataclass(frozen=True, slots=True)
class Candidate:
    """An in-limit joint solution with its confdata."""

    joints: Joints
    branch: int
    conf: ConfData


@dataclass(frozen=True, slots=True)
class TargetSolution:
    """Result of :func:`solve_target`."""

    status: TargetStatus
    chosen: Candidate | None = None
    solutions: tuple[Solution, ...] = ()  # raw IK solutions (axes wrapped to ±180°)
    out_of_reach_mm: float = 0.0
    # For status joint_limits: the solution that violates least, and its per-axis excess (deg).
    limit_violation: Joints | None = None
    axis_excess: tuple[float, ...] = ()

    @property
    def exceeded_axes(self) -> tuple[int, ...]:
        """1-based numbers of the axes outside their range (status joint_limits)."""
        return tuple(i + 1 for i, e in enumerate(self.axis_excess) if e > 0.0)


def _candidate(joints: Joints, s: Solution) -> Candidate:
    return Candidate(joints, s.branch, (quadrant(joints[0]), quadrant(joints[3]), quadrant(joints[5]), s.cfx))


def _closest(sols: Sequence[Solution], fit: Callable[[Solution], Joints | None],
             current_joints: Sequence[float] | None) -> Candidate | None:
    """The solution whose joints, as ``fit`` places them within the limits (None: it cannot), are nearest to
    ``current_joints`` (the first that fits when there are none)."""
    best: Candidate | None = None
    best_d = math.inf
    for s in sols:
        j = fit(s)
        if j is None:
            continue
        d = 0.0 if current_joints is None else axis_distance(j, current_joints)
        if d < best_d:
            best, best_d = _candidate(j, s), d
    return best


def _least_violation(model: RobotModel, sols: Sequence[Solution]) -> tuple[Joints, tuple[float, ...]]:
    kc = model.kin
    best_j: Joints | None = None
    best_e: tuple[float, ...] = ()
    best_total = math.inf
    for s in sols:
        # Bring turning axes as close to their range as whole turns allow before measuring.
        j = list(s.joints)
        for i in TURN_AXES:
            mid = 0.5 * (kc.lower[i] + kc.upper[i])
            j[i] += 360.0 * round((mid - j[i]) / 360.0)
        jt: Joints = tuple(j)  # type: ignore[assignment]
        e = limit_excess(model, jt)
        total = sum(e)
        if total < best_total:
            best_j, best_e, best_total = jt, e, total
    assert best_j is not None
    return best_j, best_e


def solve_target(
    model: RobotModel,
    pose: Pose,
    conf: Sequence[int] | None = None,
    current_joints: Sequence[float] | None = None,
    *,
    check_conf: bool = True,
) -> TargetSolution:
    """Solve one tool0 target; see the module docstring.

    ``conf`` is the robtarget's [cf1, cf4, cf6, cfx]. With ``check_conf`` and a
    ``conf``, only solutions with that confdata count (the nearest of them to
    ``current_joints`` is chosen if several). Otherwise the in-limit solution
    nearest to ``current_joints`` is chosen, or, without current joints, the
    first branch's variant nearest to the raw IK values.
    """
    raw = inverse(model, pose)
    if not raw:
        return TargetSolution(TargetStatus.out_of_reach, out_of_reach_mm=raw.out_of_reach_mm)
    sols = tuple(raw)
    if check_conf and conf is not None:
        want = tuple(int(c) for c in conf)
        best = _closest(sols, lambda s: fit_conf(model, s, want), current_joints)
        if best is not None:
            return TargetSolution(TargetStatus.ok, chosen=best, solutions=sols)
        if any(nearest_turns(model, s, s.joints) is not None for s in sols):
            return TargetSolution(TargetStatus.conf_mismatch, solutions=sols)
    else:
        best = _closest(sols, lambda s: nearest_turns(model, s, s.joints if current_joints is None else current_joints),
                        current_joints)
        if best is not None:
            return TargetSolution(TargetStatus.ok, chosen=best, solutions=sols)
    worst, excess = _least_violation(model, sols)
    return TargetSolution(TargetStatus.joint_limits, solutions=sols, limit_violation=worst, axis_excess=excess)


def all_candidates(model: RobotModel, result: TargetSolution) -> list[Candidate]:
    """Every in-limit turn variant of a result's IK solutions, with confdata."""
    return [_candidate(j, s) for s in result.solutions for j in turn_variants(model, s.joints)]


def nearest_candidate(model: RobotModel, result: TargetSolution, current_joints: Sequence[float]) -> Candidate | None:
    """The in-limit variant of a result's solutions with least axis motion from ``current_joints``."""
    best: Candidate | None = None
    best_d = math.inf
    for s in result.solutions:
        j = nearest_turns(model, s, current_joints)
        if j is None:
            continue
        d = axis_distance(j, current_joints)
        if d < best_d:
            best, best_d = _candidate(j, s), d
    return best
