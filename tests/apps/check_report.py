#!/usr/bin/env python3
"""Opens a report's index.html in headless Chromium and checks what a person
would see: every <img> loaded, the 3D view drawn (at least --min-changed of the
canvas pixels differ from its clear colour), and a screenshot that is not
blank. The page reports the first two itself in <pre id="selfcheck"> (JSON:
images, images_loaded, canvas_changed, webgl), which this script reads from
the DOM Chromium dumps after the page's scripts ran.

WebGL without a GPU: Chromium's SwiftShader (--use-angle=swiftshader
--enable-unsafe-swiftshader), --headless=new, --no-sandbox (root in CI).

Usage: check_report.py INDEX_HTML SCREENSHOT_PNG [--min-changed 0.01]
Exit 0 when every check passes, 1 with one line per failure, 77 (skip) when
no Chromium is installed.
"""
import argparse
import html
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile

FLAGS = ["--headless=new", "--no-sandbox", "--disable-gpu-sandbox", "--use-angle=swiftshader",
         "--enable-unsafe-swiftshader", "--hide-scrollbars", "--no-first-run", "--disable-extensions",
         "--allow-file-access-from-files"]


def chromium():
    for name in ("chromium", "chromium-browser", "google-chrome"):
        exe = shutil.which(name)
        if exe:
            return exe
    return None


def run(exe, args, timeout=120):
    with tempfile.TemporaryDirectory() as profile:
        return subprocess.run([exe, *FLAGS, f"--user-data-dir={profile}", *args], capture_output=True, text=True,
                              timeout=timeout)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("index")
    ap.add_argument("screenshot")
    ap.add_argument("--min-changed", type=float, default=0.01)
    ap.add_argument("--size", default="1280,2400")
    a = ap.parse_args()
    exe = chromium()
    if exe is None:
        print("check_report: no chromium on PATH (apt-get install chromium): skipped")
        return 77
    url = "file://" + os.path.abspath(a.index)
    failures = []
    dom = run(exe, ["--virtual-time-budget=15000", f"--window-size={a.size}", "--dump-dom", url])
    m = re.search(r'<pre id="selfcheck"[^>]*>(.*?)</pre>', dom.stdout, re.S)
    if not m:
        failures.append("the page wrote no self-check (<pre id=\"selfcheck\">): its scripts did not run")
        check = {}
    else:
        try:
            check = json.loads(html.unescape(m.group(1)))
        except json.JSONDecodeError:
            failures.append(f"the self-check is not JSON: {m.group(1)[:200]!r}")
            check = {}
    if check:
        if check.get("images", 0) < 1 or check.get("images_loaded") != check.get("images"):
            failures.append(f"images loaded {check.get('images_loaded')} of {check.get('images')}: "
                            f"missing {check.get('missing', [])}")
        changed = check.get("canvas_changed")
        if not isinstance(changed, (int, float)) or not changed >= a.min_changed:
            failures.append(f"3D view: {changed} of the canvas pixels differ from the clear colour "
                            f"(need >= {a.min_changed}; WebGL: {check.get('webgl')})")
    shot = run(exe, [f"--window-size={a.size}", f"--screenshot={os.path.abspath(a.screenshot)}", url])
    if not os.path.exists(a.screenshot):
        failures.append(f"no screenshot written (chromium exit {shot.returncode}): {shot.stderr[-300:]}")
    else:
        from PIL import Image  # python3-pil, with python3-matplotlib
        img = Image.open(a.screenshot).convert("L")
        lo, hi = img.getextrema()
        colours = len(img.getcolors(maxcolors=1 << 16) or range(1 << 16))
        if hi - lo < 32 or colours < 16:
            failures.append(f"the screenshot is blank (grey range {lo}..{hi}, {colours} levels)")
    for f in failures:
        print("check_report: " + f)
    if not failures:
        print(f"check_report: ok: {check.get('images')} images loaded, {check.get('canvas_changed'):.3f} of the "
              f"3D view drawn ({check.get('webgl')}), screenshot {a.screenshot}")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
