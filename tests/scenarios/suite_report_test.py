#!/usr/bin/env python3
"""suite_report_test.py SUITE_DIR: a suite folder's report.html opens in headless Chromium.

The page (written by `lgt suite`) loads from the file system with every image (the chart,
the density plot when there is one) and marks <body data-images="loaded/total">; a
screenshot is not blank. Exit 77 (skipped) when chromium is not installed.
"""
import os
import re
import shutil
import subprocess
import sys
import tempfile

suite = sys.argv[1]
page = os.path.join(suite, "report.html")
assert os.path.exists(page), page + " was not written by lgt suite"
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
assert total >= 1 and loaded == total, (loaded, total)
assert "By scenario" in dom and "runs/" in dom, dom[:500]
with tempfile.TemporaryDirectory() as tmp:
    shot = os.path.join(tmp, "suite.png")
    subprocess.run([browser, *flags, "--window-size=1300,1600", "--screenshot=" + shot, url],
                   capture_output=True, timeout=120)
    size = os.path.getsize(shot)
assert size > 30000, size  # a blank page compresses to a few kB
print("suite report ok: %d of %d images loaded, screenshot %d bytes" % (loaded, total, size))
