#!/usr/bin/env python3
"""Opens a howmodels report (index.html) in headless Chromium, as a user would, and checks it.

Usage: check_report.py INDEX_HTML [--screenshot PNG] [--width 1600] [--min-text-px 9]

Checks, each printed as `ok   ...` or `FAIL ...`:
  - every image of the page (and of its frames) loads (complete, with a natural size);
  - the page has no horizontal scroll at a viewport WIDTH px wide;
  - every text of the tree figure (fig8_tree.svg) is at least MIN_TEXT_PX high as rendered
    on the page: its font size in the SVG times the scale at which the page shows the image;
    and no text of it leaves the figure;
  - the console shows no error (nor an uncaught exception, nor a failed request);
  - the page needs no network: every request is for a local file.
With --screenshot the whole page is saved there as a PNG (a test artifact).

Drives Debian's chromium (HOWMODELS_CHROMIUM, default /usr/bin/chromium) with Playwright for
Python (scripts/setup-test.sh installs both; Playwright's own browsers are never downloaded),
with a fresh profile and the background services off, so that it never reaches the network.
Exit status: 0 every check passed, 1 a check failed, 3 a prerequisite is missing.
"""

import argparse
import os
import shutil
import sys
import tempfile
from pathlib import Path

CHROMIUM_ARGS = [
    "--no-sandbox",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
]

# Every <text> of an SVG document: its string, em size and box (CSS px of the document, which
# shows the SVG at its natural size).
SVG_TEXTS = """() => {
  const svg = document.documentElement;
  const w = svg.width.baseVal.value, h = svg.height.baseVal.value;
  const texts = [...document.querySelectorAll('text')].map(t => {
    const r = t.getBoundingClientRect();
    return {text: t.textContent.trim(), px: parseFloat(getComputedStyle(t).fontSize),
            left: r.left, right: r.right, top: r.top, bottom: r.bottom};
  });
  return {w, h, texts};
}"""

# Every image of a frame: source, whether it loaded, natural and shown size.
IMAGES = """() => [...document.images].map(i => {
  const r = i.getBoundingClientRect();
  return {src: i.currentSrc || i.src, complete: i.complete, nw: i.naturalWidth, nh: i.naturalHeight,
          shown: r.width};
})"""

SCROLL = """() => ({scroll: document.documentElement.scrollWidth, client: document.documentElement.clientWidth})"""


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("index")
    ap.add_argument("--screenshot")
    ap.add_argument("--width", type=int, default=1600)
    ap.add_argument("--min-text-px", type=float, default=9.0)
    a = ap.parse_args()

    chromium = os.environ.get("HOWMODELS_CHROMIUM", "/usr/bin/chromium")
    if not (os.path.isfile(chromium) and os.access(chromium, os.X_OK)):
        print(f"check_report: no chromium at {chromium} (scripts/setup-test.sh installs it)", file=sys.stderr)
        return 3
    try:
        from playwright.sync_api import sync_playwright
    except ImportError as e:
        print(f"check_report: Playwright for Python is not importable ({e}; scripts/setup-test.sh "
              "installs it into $HOME/.cache/howmodels/browser-venv)", file=sys.stderr)
        return 3
    index = Path(a.index).resolve()
    if not index.is_file():
        print(f"check_report: {index}: no such file", file=sys.stderr)
        return 2

    failures = []

    def check(ok, what):
        print(("ok   " if ok else "FAIL ") + what)
        if not ok:
            failures.append(what)

    profile = tempfile.mkdtemp(prefix="howmodels-chromium-")
    try:
        with sync_playwright() as p:
            ctx = p.chromium.launch_persistent_context(
                profile, executable_path=chromium, headless=True, args=CHROMIUM_ARGS,
                viewport={"width": a.width, "height": 1000})
            ctx.set_default_timeout(120_000)
            page = ctx.new_page()
            errors = []
            page.on("console", lambda m: errors.append(f"console {m.type}: {m.text}") if m.type == "error" else None)
            page.on("pageerror", lambda e: errors.append(f"uncaught: {e}"))
            page.on("requestfailed", lambda r: errors.append(f"request failed: {r.url} ({r.failure})"))
            remote = []
            page.on("request", lambda r: None if r.url.startswith(("file:", "data:")) else remote.append(r.url))
            page.goto(index.as_uri(), wait_until="load")

            images = []
            for frame in page.frames:
                images += frame.evaluate(IMAGES)
                s = frame.evaluate(SCROLL)
                where = "the page" if frame == page.main_frame else f"frame {frame.url}"
                check(s["scroll"] <= s["client"],
                      f"no horizontal scroll in {where} at {a.width} px: content {s['scroll']} px wide, "
                      f"view {s['client']} px")
            check(len(images) > 0, f"the page shows images ({len(images)})")
            bad = [i["src"] for i in images if not i["complete"] or i["nw"] == 0]
            check(not bad, f"every image loads ({len(images) - len(bad)} of {len(images)})"
                  + (f"; not: {', '.join(bad[:5])}" if bad else ""))

            trees = [i for i in images if i["src"].endswith("fig8_tree.svg") and i["nw"] > 0]
            check(len(trees) > 0, "the page shows the tree figure (fig8_tree.svg)")
            svg_page = ctx.new_page()
            for t in trees:
                scale = t["shown"] / t["nw"]
                svg_page.set_viewport_size({"width": max(int(t["nw"]) + 20, 400), "height": 1000})
                svg_page.goto(t["src"], wait_until="load")
                d = svg_page.evaluate(SVG_TEXTS)
                name = "/".join(t["src"].split("/")[-2:])
                texts = d["texts"]
                small = sorted(texts, key=lambda x: x["px"])[:1]
                smallest = small[0]["px"] * scale if small else 0.0
                check(bool(texts) and smallest >= a.min_text_px,
                      f"{name}: every text at least {a.min_text_px:g} px high as rendered "
                      f"({len(texts)} texts; figure {d['w']:g} x {d['h']:g} px shown at {100 * scale:.0f}%, "
                      f"smallest text {smallest:.1f} px"
                      + (f": {small[0]['text'][:40]!r}" if small and smallest < a.min_text_px else "") + ")")
                outside = [x["text"] for x in texts
                           if x["left"] < -1 or x["right"] > d["w"] + 1 or x["top"] < -1 or x["bottom"] > d["h"] + 1]
                check(not outside, f"{name}: no text leaves the figure"
                      + (f" ({len(outside)}, e.g. {outside[0][:60]!r})" if outside else ""))
            svg_page.close()
            check(not errors, "the console shows no error" + (f": {'; '.join(errors[:5])}" if errors else ""))
            check(not remote, "the page needs no network (every request is for a local file)"
                  + (f": {', '.join(remote[:5])}" if remote else ""))
            if a.screenshot:
                Path(a.screenshot).parent.mkdir(parents=True, exist_ok=True)
                page.screenshot(path=a.screenshot, full_page=True)
                print(f"screenshot: {a.screenshot}")
            ctx.close()
    finally:
        shutil.rmtree(profile, ignore_errors=True)
    print("all checks passed" if not failures else f"{len(failures)} check(s) failed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
