#!/usr/bin/env python3
"""suite_report_test.py SUITE_DIR: a suite folder's report.html opens in headless Chromium.

The page (written by `lgt suite`) loads from the file system with every image (the chart,
the density plot when there is one), shows its tables and run links, and a screenshot is
not blank (tests/headless_page.py). Exit 77 (skipped) when chromium is not installed.
"""
import os
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
import headless_page  # noqa: E402

page = os.path.join(sys.argv[1], "report.html")
assert os.path.exists(page), page + " was not written by lgt suite"
with tempfile.TemporaryDirectory() as tmp:
    loaded, total, size, dom = headless_page.open_page(page, 1, os.path.join(tmp, "suite.png"),
                                                       "1300,1600")
assert "By scenario" in dom and "runs/" in dom, dom[:500]
print("suite report ok: %d of %d images loaded, screenshot %d bytes" % (loaded, total, size))
