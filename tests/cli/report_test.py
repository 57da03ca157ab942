#!/usr/bin/env python3
"""report_test.py LGT SUMOCFG OUT: report.html of a run opens in headless Chromium.

A short run with snapshots writes report.html; `lgt report` rewrites it. Chromium (Debian's
`chromium`) loads the page from the file system: every image (charts, snapshot pictures)
loads (the page marks <body data-images="loaded/total">), and a screenshot is not blank.
Exit 77 (skipped) when chromium is not installed.
"""
import os
import re
import shutil
import subprocess
import sys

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

browser = shutil.which("chromium")
if browser is None:
    print("chromium is not installed: the page was not opened (apt-get install chromium)")
    sys.exit(77)
flags = ["--headless", "--no-sandbox", "--disable-gpu", "--allow-file-access-from-files",
         "--virtual-time-budget=10000"]
url = "file://" + os.path.abspath(page)
dom = subprocess.run([browser, *flags, "--dump-dom", url], capture_output=True, text=True,
                     timeout=120).stdout
m = re.search(r'data-images="(\d+)/(\d+)"', dom)
assert m, "the page's load handler did not run:\n" + dom[:500]
loaded, total = int(m.group(1)), int(m.group(2))
assert total >= 4 and loaded == total, (loaded, total)
shot = os.path.join(out, "report_screenshot.png")
subprocess.run([browser, *flags, "--window-size=1300,2000", "--screenshot=" + shot, url],
               capture_output=True, timeout=120)
size = os.path.getsize(shot)
assert size > 30000, size  # a blank page compresses to a few kB
print("report ok: %d of %d images loaded, screenshot %d bytes" % (loaded, total, size))
