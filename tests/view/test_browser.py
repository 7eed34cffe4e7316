"""The page in a real browser (headless Chromium through Playwright): it draws, lists, jumps and plays.

Skipped, with the package to install named, when Playwright or Chromium is missing (``.ci/run`` installs
Debian's ``chromium``).
"""

from __future__ import annotations

import struct

import pytest

from tests.view.conftest import need_browser



def test_no_console_errors_and_the_canvas_draws(green_page):
    assert green_page.errors == []
    assert [m for m in green_page.console if m[0] == "error"] == []
    stats = green_page.call("window.rapidlintView.pixelStats()")
    # most of the canvas is the cell, and it is drawn in many colours (shading, parts, paths), not one fill
    assert stats["differ"] > 0.3 * stats["pixels"]
    assert stats["colours"] > 40
    assert green_page.call("window.rapidlintView.renders") >= 1


def test_nothing_is_fetched(browser, green_page_file):
    page = browser.open(green_page_file)
    requests = []
    page.page.on("request", lambda r: requests.append(r.url))
    page.page.reload()
    page.wait_ready()
    page.page.close()
    assert [u for u in requests if not u.startswith(("file:", "data:", "blob:"))] == []
    assert len([u for u in requests if u.startswith("file:")]) == 1  # the page itself


def test_side_panel_lists_the_findings(green_page, green_data):
    items = green_page.page.locator("#findings li.finding")
    codes = [items.nth(i).locator(".code").inner_text() for i in range(items.count())]
    assert codes == [f["code"] for f in green_data["findings"]]
    assert "RL310" in codes
    rl310 = items.nth(codes.index("RL310"))
    assert "error" in rl310.get_attribute("class")
    assert "60.0 mm into pallet_gr" in rl310.inner_text()


def test_clicking_a_finding_moves_the_timeline(green_page, green_data):
    green_page.call("window.rapidlintView.setTime(0)")
    index = [f["code"] for f in green_data["findings"]].index("RL310")
    finding = green_data["findings"][index]
    green_page.page.locator("#findings li.finding").nth(index).click()
    state = green_page.call("window.rapidlintView.state")
    assert state["selected"] == index
    assert state["t"] == pytest.approx(finding["t"], abs=1e-6)
    assert state["frame"] == finding["frame"]
    assert state["statement"]["line"] == 37
    assert float(green_page.page.locator("#time").input_value()) == pytest.approx(finding["t"], abs=0.01)
    assert green_page.page.locator("#detail").is_visible()
    assert "Hint:" in green_page.page.locator("#detail-hint").inner_text()
    assert "fixtures/programs/seed/green_release_offset.mod:37" in green_page.page.locator("#stmt-where").inner_text()


def _slide(page, value) -> dict:
    page.page.locator("#time").evaluate(
        "(el, v) => { el.value = String(v); el.dispatchEvent(new Event('input', {bubbles: true})); }", value)
    return page.call("window.rapidlintView.state")


def test_slider_ends_show_the_traces_first_and_last_joints(green_page, green_run, green_data):
    trace = green_run.trace
    start = _slide(green_page, 0)
    assert start["frame"] == 0
    assert start["joints"] == pytest.approx(list(trace.initial_joints), abs=1e-3)
    end = _slide(green_page, green_data["duration"])
    assert end["frame"] == len(green_data["timeline"]["t"]) - 1
    assert end["joints"] == pytest.approx(list(trace.final_joints), abs=1e-3)
    # the links are drawn where the Python side put them for that frame
    poses = green_data["timeline"]["poses"][-1]
    drawn = green_page.call("window.rapidlintView.bodyPositions()")
    assert len(drawn) == 7
    for i, p in enumerate(drawn):
        assert p == pytest.approx(poses[i * 7:i * 7 + 3], abs=1e-3)


def test_play_advances_time(green_page):
    _slide(green_page, 0)
    green_page.page.locator("#play").click()
    green_page.page.wait_for_timeout(600)
    state = green_page.call("window.rapidlintView.state")
    green_page.page.locator("#play").click()
    assert state["playing"] is True
    assert state["t"] > 0.2
    assert green_page.call("window.rapidlintView.state.playing") is False


def _png_size(path) -> tuple[int, int]:
    data = path.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    return struct.unpack(">II", data[16:24])


def test_png_at_a_finding(browser, green_page_file, green_data, tmp_path):
    from rapidlint.view.browser import render_png

    out = tmp_path / "green.png"
    state = render_png(green_page_file, out, green_data, at="RL310", size=(900, 600), browser=browser)
    assert _png_size(out) == (900, 600)
    assert state["statement"]["line"] == 37
    assert state["selected"] == [f["code"] for f in green_data["findings"]].index("RL310")


def test_png_at_a_statement_and_a_time(browser, green_page_file, green_data, tmp_path):
    from rapidlint.view.browser import render_png

    state = render_png(green_page_file, tmp_path / "a.png", green_data, at="green_release_offset.mod:31",
                       size=(600, 400), browser=browser)
    assert state["statement"]["line"] == 31
    state = render_png(green_page_file, tmp_path / "b.png", green_data, at="12.5", size=(600, 400), browser=browser)
    assert state["t"] == pytest.approx(12.5)


def test_without_webgl_the_page_says_so_and_lists_the_findings(green_page_file, green_data):
    need_browser()
    from rapidlint.view.browser import Browser, BrowserError

    with Browser(extra_args=("--disable-3d-apis",)) as nogl:
        page = nogl.open(green_page_file, check=False)
        page.page.wait_for_function("window.rapidlintView && window.rapidlintView.errors.length > 0")
        assert page.page.locator("#no-webgl").is_visible()
        items = page.page.locator("#findings li").all_inner_texts()
        assert [t.split()[0] for t in items] == [f["code"] for f in green_data["findings"]]
        with pytest.raises(BrowserError, match="WebGL"):
            page.wait_ready()
