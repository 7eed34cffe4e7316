"""The run as key frames: where every link, the tool and a held part are at each moment of the trace.

A key frame is one moment the trace knows the robot's joints: the start, every path sample of every motion
segment (at ``time_start + s · duration``), every grip, release and I/O statement (the robot standing still:
joints carried forward), and the end. The page shows the last key frame at or before the slider's time, so what
it draws is always a pose the simulation computed, never one interpolated in the browser.

Link poses come from :func:`rapidlint.kinematics.link_frames.link_frames` (the project's forward kinematics),
placed in the world by the robot base; the browser only sets object transforms.
"""

from __future__ import annotations

import bisect
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

from rapidlint.kinematics.frames import Pose, pose_inv, pose_mult
from rapidlint.kinematics.link_frames import FLANGE_TO_TOOL0, link_frames

if TYPE_CHECKING:  # pragma: no cover
    from rapidlint.execution.trace import SourceRef, Trace

# Rounding of the embedded numbers: 0.01 mm and 1e-5 of a quaternion component are far below a pixel.
POS_DIGITS = 2
QUAT_DIGITS = 5
JOINT_DIGITS = 4

# Bodies moved per key frame: links 1..6 and tool0 (the tool's shapes are placed in tool0).
BODY_NAMES = ("link1", "link2", "link3", "link4", "link5", "link6", "tool0")


def pose_list(p: Pose) -> list[float]:
    """A pose as the page reads it: ``[x, y, z, qw, qx, qy, qz]``, rounded."""
    (x, y, z), (w, qx, qy, qz) = p
    return [round(x, POS_DIGITS), round(y, POS_DIGITS), round(z, POS_DIGITS), round(w, QUAT_DIGITS),
            round(qx, QUAT_DIGITS), round(qy, QUAT_DIGITS), round(qz, QUAT_DIGITS)]


@dataclass(slots=True)
class Statements:
    """The statements the run passed through, numbered in order of first appearance."""

    items: list[dict] = field(default_factory=list)
    _index: dict[tuple[str, int], int] = field(default_factory=dict)
    texts: dict[str, list[str]] = field(default_factory=dict)  # path -> the file's lines

    def of(self, src: "SourceRef | None") -> int | None:
        if src is None:
            return None
        key = (src.path, src.line)
        i = self._index.get(key)
        if i is None:
            lines = self.texts.get(src.path, [])
            text = lines[src.line - 1].strip() if 0 < src.line <= len(lines) else ""
            i = self._index[key] = len(self.items)
            self.items.append({"path": src.path, "line": src.line, "routine": src.routine or "",
                               "text": text[:160]})
        return i


@dataclass(slots=True)
class _Key:
    t: float
    order: int  # ties at one time: segment samples in their order, then events
    joints: tuple[float, ...] | None
    tcp: Pose | None
    stmt: int | None
    seg: int | None
    tool: str | None = None
    excess: tuple[float, ...] = ()
    grip: int | None = None  # index in trace.grips of the event at this key


@dataclass(slots=True)
class Timeline:
    """Key frames (parallel lists) and the held parts' poses."""

    t: list[float] = field(default_factory=list)  # not rounded: findings look their frame up in these
    joints: list[list[float]] = field(default_factory=list)
    poses: list[list[float]] = field(default_factory=list)  # per frame: 7 bodies x 7 numbers, flat
    tcp: list[list[float]] = field(default_factory=list)
    stmt: list[int | None] = field(default_factory=list)
    seg: list[int | None] = field(default_factory=list)
    tool: list[str | None] = field(default_factory=list)
    bad_axes: list[list[int]] = field(default_factory=list)  # axes (1..6) outside their range in this frame
    held: list[list | None] = field(default_factory=list)  # [part id, pose list] while a part is held

    def frame_at(self, time: float) -> int:
        """The last key frame at or before ``time`` (0 before the start)."""
        return max(0, bisect.bisect_right(self.t, time + 1e-9) - 1)

    def as_json(self) -> dict:
        return {"t": [round(t, 4) for t in self.t], "joints": self.joints, "poses": self.poses, "tcp": self.tcp, "stmt": self.stmt,
                "seg": self.seg, "tool": self.tool, "bad": self.bad_axes, "held": self.held,
                "bodies": list(BODY_NAMES)}


def _keys(trace: "Trace", statements: Statements) -> list[_Key]:
    keys: list[_Key] = [_Key(0.0, 0, tuple(trace.initial_joints), None, None, None)]
    order = 1
    for seg in trace.segments:
        stmt = statements.of(seg.source)
        dur = max(0.0, seg.duration_s)
        keys.append(_Key(seg.time_start, order, tuple(seg.start_joints) if seg.start_joints else None,
                         seg.start_tcp_world, stmt, seg.index, seg.tool, tuple(seg.axis_excess)))
        order += 1
        for sample in seg.samples:
            if sample.joints is None:  # out of reach here: the robot is not drawn anywhere new
                continue
            keys.append(_Key(seg.time_start + sample.s * dur, order, tuple(sample.joints), sample.tcp, stmt,
                             seg.index, seg.tool, tuple(sample.excess)))
            order += 1
    for i, g in enumerate(trace.grips):
        keys.append(_Key(g.time, order, tuple(g.joints) if g.joints else None, g.tcp_world,
                         statements.of(g.source), g.segment, g.tool, grip=i))
        order += 1
    for ev in trace.io_events:
        keys.append(_Key(ev.time, order, None, None, statements.of(ev.source), None))
        order += 1
        if ev.kind == "wait" and ev.wait_s > 0:  # the statement stays current until the wait ends
            keys.append(_Key(ev.time + ev.wait_s, order, None, None, statements.of(ev.source), None))
            order += 1
    end_stmt = statements.of(trace.termination_source)
    keys.append(_Key(max(trace.sim_time_s, keys[-1].t if keys else 0.0), 1 << 30,
                     tuple(trace.final_joints) if trace.final_joints else None, None, end_stmt, None))
    keys.sort(key=lambda k: (k.t, k.order))
    return keys


def build_timeline(trace: "Trace", statements: Statements) -> Timeline:
    """The key frames of ``trace`` (see the module docstring)."""
    robot = trace.robot
    base = trace.cell.robot.base.as_tuple()
    tframes = {seg.tool: seg.tcp for seg in trace.segments}
    tl = Timeline()
    joints: tuple[float, ...] = tuple(trace.initial_joints)
    tool: str | None = trace.segments[0].tool if trace.segments else None
    stmt: int | None = None
    seg: int | None = None
    holding: dict[int, Pose] = {}  # part id -> its pose in the TCP frame, from its grip until its release
    for k in _keys(trace, statements):
        if k.grip is not None:
            g = trace.grips[k.grip]
            if g.part is not None and g.kind == "grip" and g.part_pose is not None:
                holding[g.part] = pose_mult(pose_inv(g.tcp_world), g.part_pose)
            elif g.part is not None and g.kind == "release":
                holding.pop(g.part, None)
        if k.joints is not None and len(k.joints) == 6:
            joints = k.joints
        if k.tool is not None:
            tool = k.tool
        if k.stmt is not None:
            stmt = k.stmt
        seg = k.seg if k.seg is not None else seg
        links = [pose_mult(base, f) for f in link_frames(robot, joints)]
        tool0 = pose_mult(links[5], FLANGE_TO_TOOL0)
        # The TCP from the trace where it says, else from tool0 and the tool's TCP frame.
        tcp = k.tcp if k.tcp is not None and k.joints is not None else pose_mult(
            tool0, tframes.get(tool or "", ((0.0, 0.0, 0.0), (1.0, 0.0, 0.0, 0.0))))
        flat: list[float] = []
        for p in (*links, tool0):
            flat.extend(pose_list(p))
        held = None
        for pid, off in holding.items():  # one part at a time: the tool holds one
            held = [pid, pose_list(pose_mult(tcp, off))]
            break
        tl.t.append(k.t)
        tl.joints.append([round(v, JOINT_DIGITS) for v in joints])
        tl.poses.append(flat)
        tl.tcp.append([round(v, POS_DIGITS) for v in tcp[0]])
        tl.stmt.append(stmt)
        tl.seg.append(seg)
        tl.tool.append(tool)
        tl.bad_axes.append([i + 1 for i, e in enumerate(k.excess) if e > 1e-6])
        tl.held.append(held)
    return tl
