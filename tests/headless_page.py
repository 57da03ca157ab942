"""Opens one of lgt's report pages in headless Chromium (Debian's `chromium`), for tests.

open_page(page, min_images, shot, size) loads the page from the file system, checks that
its load handler marked <body data-images="loaded/total"> with every image loaded (at least
`min_images`), takes a screenshot of `size` into `shot` and checks that it is not blank.
Returns (loaded, total, screenshot bytes, the page's DOM). Exits 77 (ctest: skipped) when
chromium is not installed.
"""
import os
import re
import shutil
import subprocess
import sys


def open_page(page, min_images, shot, size="1300,2000"):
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
    assert total >= min_images and loaded == total, (loaded, total)
    subprocess.run([browser, *flags, "--window-size=" + size, "--screenshot=" + shot, url],
                   capture_output=True, timeout=120)
    shot_bytes = os.path.getsize(shot)
    assert shot_bytes > 30000, shot_bytes  # a blank page compresses to a few kB
    return loaded, total, shot_bytes, dom
