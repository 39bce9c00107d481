"""What thousands of stamps cost the browser player: frame times while a page with 5 000
stamps (and a trail among them) plays on, in headless Debian chromium through the offline
HTML player (the notebook's player is the same code). A benchmark, not a test.

Run from the repository root:  python bench/bench_marks.py [--stamps N]

The page: a turtle stamps 50 stars a tick along a spiral for N / 50 ticks, then draws a trail
for 300 ticks more. Measured while playing those 300 ticks at 60 ticks a second: the interval
between animation frames (median, 95th percentile) and the player's own drawing time a frame;
one whole redraw of the page (a zoom, an observer switch) at its last tick; and a scrub
backwards, the timeline dragged from the last tick to the first in steps of `SCRUB` ticks
(each a seek backwards: the player's drawing time of each).
"""

from __future__ import annotations

import argparse
import shutil
import statistics
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from bench_browser import CHROMIUM_ARGS, PLAY, percentile  # noqa: E402 -- its play, stats

from mwturtle import Project  # noqa: E402 -- needs the sys.path entry above
from mwturtle.notebook.export import render_html  # noqa: E402

PER_TICK = 50
AFTER = 300
PROGRAM = """newturtle "s setsh "star setsize 20 pd
repeat {ticks} [repeat {per_tick} [stamp fd 2 rt 5] wait 0]
setsh "turtle setc "blue forever [fd 1 rt 1]
"""

SCRUB = 10
SCRUB_BACK = """async (step) => {
  const view = window.mwturtleView;
  const player = view.player;
  const last = view.store().recording.lastTick;
  player.invalidate();
  player.draw(last);
  const times = [];
  for (let tick = last - step; tick >= 0; tick -= step) {
    const start = performance.now();
    player.draw(tick);
    times.push(performance.now() - start);
  }
  return times;
}"""

REDRAW = """async () => {
  const view = window.mwturtleView;
  const times = [];
  for (let round = 0; round < 5; round += 1) {
    view.player.invalidate();
    const start = performance.now();
    view.player.draw(view.tick);
    times.push(performance.now() - start);
  }
  return times;
}"""


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--stamps", type=int, default=5000)
    arguments = parser.parse_args()
    from playwright.sync_api import sync_playwright  # noqa: PLC0415 - optional dependency

    stamping = arguments.stamps // PER_TICK
    project = Project()
    project.run(PROGRAM.format(ticks=stamping, per_tick=PER_TICK), ticks=stamping + AFTER)
    recording = project.page.recording
    stamps = len(recording.records("marks")["tick"])
    folder = Path(tempfile.mkdtemp(prefix="mwturtle_bench_"))
    try:
        page_file = folder / "stamps.html"
        page_file.write_text(render_html(recording, None, speed=60), encoding="utf-8")
        chromium = shutil.which("chromium") or "/usr/bin/chromium"
        with sync_playwright() as playwright:
            browser = playwright.chromium.launch(executable_path=chromium, args=CHROMIUM_ARGS)
            page = browser.new_page(viewport={"width": 900, "height": 700})
            page.goto(page_file.as_uri())
            page.wait_for_function(
                "() => window.mwturtleView && !window.mwturtleView.store().recording.empty"
            )
            played = page.evaluate(PLAY, [stamping + 1, recording.last_tick])
            shown = page.evaluate("() => window.mwturtleView.player.marksDrawn")
            redraws = page.evaluate(REDRAW)
            scrub = page.evaluate(SCRUB_BACK, SCRUB)
            browser.close()
    finally:
        shutil.rmtree(folder, ignore_errors=True)
    intervals, draws = played["intervals"], played["draws"]
    print(f"{stamps} stamps on the page ({shown} shown), {recording.segment_count} "
          f"segments, playing ticks {stamping + 1}-{recording.last_tick}")
    print(f"  frames: {len(intervals)}, interval median {statistics.median(intervals):.1f} ms, "
          f"p95 {percentile(intervals, 0.95):.1f} ms; player draw median "
          f"{statistics.median(draws):.2f} ms, p95 {percentile(draws, 0.95):.2f} ms")
    print(f"  a whole redraw (zoom, observer): median {statistics.median(redraws):.0f} ms")
    print(f"  a scrub backwards, {len(scrub)} seeks {SCRUB} ticks apart: median "
          f"{statistics.median(scrub):.1f} ms, p95 {percentile(scrub, 0.95):.1f} ms, "
          f"longest {max(scrub):.0f} ms, all {sum(scrub):.0f} ms")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
