#!/usr/bin/env python3
"""report_test.py LGT SUMOCFG OUT: report.html of a run opens in headless Chromium.

A short run with snapshots writes report.html; `lgt report` rewrites it. Chromium (Debian's
`chromium`) loads the page from the file system: every image (charts, snapshot pictures)
loads (the page marks <body data-images="loaded/total">), and a screenshot is not blank.
Exit 77 (skipped) when chromium is not installed.
"""
import os
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
import headless_page  # noqa: E402

lgt, cfg, out = sys.argv[1:4]
shutil.rmtree(out, ignore_errors=True)
env = dict(os.environ)
r = subprocess.run([lgt, "run", cfg, "-p", "cv", "--end", "60", "--snapshots", "-q", "-o", out],
                   capture_output=True, text=True, env=env)
assert r.returncode == 0, r.stderr
assert "report: " in r.stdout, r.stdout
page = os.path.join(out, "report.html")
html = open(page, encoding="utf-8").read()
for needle in ("Forecast metrics", "by manoeuvre", "report/over_time.png",
               "report/by_maneuver.png", "report/calibration.png", "snapshots/"):
    assert needle in html, needle
mtime = os.path.getmtime(page)
r = subprocess.run([lgt, "report", out], capture_output=True, text=True)
assert r.returncode == 0 and os.path.getmtime(page) >= mtime, r.stderr
bad = subprocess.run([lgt, "report", os.path.join(out, "snapshots")], capture_output=True,
                     text=True)
assert bad.returncode == 2 and "metrics.json" in bad.stderr, (bad.returncode, bad.stderr)

loaded, total, size, _ = headless_page.open_page(page, 4,
                                                os.path.join(out, "report_screenshot.png"))
print("report ok: %d of %d images loaded, screenshot %d bytes" % (loaded, total, size))
