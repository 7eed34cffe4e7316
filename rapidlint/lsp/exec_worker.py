"""The execution tier of one task, in a process of its own (started by the language server, killed by a newer edit).

Reads one JSON request on stdin — ``files`` (the task's files), ``only`` (the file the task is found by),
``sources`` (open buffers: path → text), ``config`` and ``no_plugins`` — and writes the execution tier's findings
and the texts they were computed on as JSON to stdout.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path


def main() -> int:
    from rapidlint.diagnostics import Tier
    from rapidlint.engine import Linter
    from rapidlint.source import SourceFile

    request = json.load(sys.stdin)
    linter = Linter(no_plugins=bool(request.get("no_plugins")), config=request.get("config"),
                    tiers={Tier.execution})
    sources = {Path(p): SourceFile.from_text(t, p) for p, t in request.get("sources", {}).items()}
    files = [Path(p) for p in request["files"]]
    report = linter.lint_discovered(linter.discover(files), sources=sources, only=request.get("only"))
    texts = {}
    for display, source in report.sources.items():
        p = Path(display)
        texts[str(p if p.is_absolute() else (Path.cwd() / p).resolve())] = source.text
    json.dump({"diagnostics": [d.to_json() for d in report.diagnostics if d.tier is Tier.execution],
               "texts": texts, "moves": _moves(report)}, sys.stdout)
    return 0


# A move inside a loop runs many times; the hover shows the first few visits of each.
VISITS_PER_MOVE = 3


def _moves(report) -> list[dict]:
    """Where each simulated move of the task ended: joints, confdata, status and reach margin (for the hover)."""
    from rapidlint.context import AnalysisFailed
    from rapidlint.execution import simulate
    from rapidlint.kinematics.opw import reach_margin

    out: list[dict] = []
    seen: dict[tuple[str, int], int] = {}
    repeated: set = set()
    for tctx in report.contexts:
        if "cell" not in tctx.inputs:
            continue
        try:
            trace = tctx.analysis(simulate)
        except AnalysisFailed:
            continue  # reported as RL001 by the engine
        for seg in trace.segments:
            span = seg.source.span
            if span is None:
                continue
            path = Path(seg.source.path)
            path = path if path.is_absolute() else (Path.cwd() / path).resolve()
            line = span.line
            key = (str(path), line)
            ends = tuple(round(j, 1) for j in seg.end_joints) if seg.end_joints is not None else seg.status.value
            if (key, ends) in repeated or seen.get(key, 0) >= VISITS_PER_MOVE:
                continue  # the same end again (a loop), or enough visits of this move
            repeated.add((key, ends))
            seen[key] = seen.get(key, 0) + 1
            margin = None
            if seg.tool0_base is not None:
                try:
                    margin = reach_margin(trace.robot, seg.tool0_base)
                except ValueError:  # a zero quaternion: reported by the rules
                    margin = None
            out.append({"path": str(path), "line": line, "instruction": seg.instruction,
                        "target": seg.target_name, "target_text": seg.target_text,
                        "joints": list(seg.end_joints) if seg.end_joints is not None else None,
                        "conf": list(seg.end_conf) if seg.end_conf is not None else None,
                        "status": seg.status.value, "reach_margin_mm": margin,
                        "reach_deficit_mm": seg.reach_deficit_mm})
    return out


if __name__ == "__main__":
    sys.exit(main())
