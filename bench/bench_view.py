"""Size and speed of ``rapidlint view`` on the seed's 14-block orange pyramid; prints figures, asserts nothing.

Run:  python bench/bench_view.py [--runs N]

Figures (median of N runs):

* the page: HTML size (and how much of it is the run's data and how much three.js), key frames;
* generation: the run document and the page from the engine's trace (the check itself, which the view runs first,
  is measured by bench_pyramid.py), and the whole ``rapidlint view -o`` command in this process;
* in headless Chromium (when Playwright and Chromium are here): load to first frame, i.e. from navigation start to
  the end of the first WebGL render (``performance.now()`` when the page's first render returns), and the time
  one jump of the timeline takes in the page.
"""

from __future__ import annotations

import argparse
import statistics
import sys
import tempfile
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))

from bench_pyramid import CELL, PYRAMID, median_s  # noqa: E402  (the pyramid benchmark's program, cell and timer)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=5)
    args = ap.parse_args()

    from rapidlint.view.browser import Browser, missing
    from rapidlint.view.page import _asset, build_page, json_for_script
    from rapidlint.view.run import simulate_paths

    run = simulate_paths([PYRAMID], CELL, no_plugins=True)
    data = run.data()
    page = build_page(data)
    size = len(page.encode("utf-8"))
    data_size = len(json_for_script(data).encode("utf-8"))
    three_size = len(_asset("vendor/three.min.js").encode("utf-8"))
    print(f"page: {size / 1024:.0f} KiB ({data_size / 1024:.0f} KiB run data, {three_size / 1024:.0f} KiB three.js, "
          f"{(size - data_size - three_size) / 1024:.0f} KiB page script, style, markup); "
          f"{len(data['timeline']['t'])} key frames, {len(data['segments'])} moves, {len(data['parts'])} parts")
    doc = median_s(lambda: run.data(), args.runs)
    html = median_s(lambda: build_page(run.data()), args.runs)
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "run.html"

        def command():
            from rapidlint.cli import main as cli
            cli(["view", "--cell", str(CELL), str(PYRAMID), "-o", str(out)])

        whole = median_s(command, args.runs)
        print(f"generation (median of {args.runs}): run document {doc * 1000:.0f} ms, document + page "
              f"{html * 1000:.0f} ms; whole `rapidlint view -o` in process (check + simulation + page) "
              f"{whole * 1000:.0f} ms")
        why = missing()
        if why:
            print(f"browser: skipped ({why})")
            return 0
        out.write_text(page, encoding="utf-8")
        loads, jumps = [], []
        with Browser() as browser:
            for _ in range(args.runs):
                p = browser.open(out)
                loads.append(p.call("window.rapidlintView.firstFrameMs"))
                t0 = p.call("performance.now()")
                p.call("() => { const v = window.rapidlintView; for (let i = 0; i < 100; i++) "
                       "v.setTime(v.data.duration * i / 100); }")
                p.call("() => new Promise(r => requestAnimationFrame(r))")
                jumps.append((p.call("performance.now()") - t0) / 100)
                p.page.close()
        print(f"headless Chromium (SwiftShader), median of {args.runs}: load to first frame "
              f"{statistics.median(loads):.0f} ms (min {min(loads):.0f}, max {max(loads):.0f}); one timeline jump (poses, parts, panel; the render follows) "
              f"{statistics.median(jumps):.2f} ms")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
