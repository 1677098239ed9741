"""Shared by the explorer's browser test and its screenshot script: start `granshear serve`
on a free loopback port, and a headless Debian Chromium driven through chromedriver.

Chromium runs as root in CI, hence --no-sandbox; the other flags keep it off the network
(no component updates, sync or QUIC) and a fresh --user-data-dir keeps runs independent.
"""

import contextlib
import os
import re
import subprocess
import tempfile
import time

from selenium import webdriver
from selenium.webdriver.chrome.service import Service
from selenium.webdriver.support.ui import WebDriverWait

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
BINARY = os.environ.get("GRANSHEAR", os.path.join(ROOT, "target", "release", "granshear"))


@contextlib.contextmanager
def server():
    """`granshear serve --port 0`; yields its base URL and stops it (SIGINT, as Ctrl-C)."""
    proc = subprocess.Popen([BINARY, "serve", "--port", "0"], stdout=subprocess.PIPE, text=True)
    try:
        line = proc.stdout.readline()
        match = re.search(r"http://[\d.:]+/", line)
        if not match:
            raise RuntimeError(f"granshear serve printed {line!r}")
        yield match.group(0).rstrip("/")
    finally:
        proc.send_signal(2)
        try:
            proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            proc.kill()
            raise RuntimeError("granshear serve did not stop on SIGINT within 10 s")
        if proc.returncode != 0:
            raise RuntimeError(f"granshear serve exited with {proc.returncode} on SIGINT")


@contextlib.contextmanager
def browser(width=1400, height=1000):
    """A headless Chromium window of the given size."""
    profile = tempfile.mkdtemp(prefix="granshear-chromium-")
    options = webdriver.ChromeOptions()
    options.binary_location = os.environ.get("CHROMIUM", "/usr/bin/chromium")
    for flag in [
        "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
        "--disable-background-networking", "--disable-component-update", "--disable-sync",
        "--disable-dev-shm-usage", f"--user-data-dir={profile}", f"--window-size={width},{height}",
    ]:
        options.add_argument(flag)
    service = Service(os.environ.get("CHROMEDRIVER", "/usr/bin/chromedriver"))
    driver = webdriver.Chrome(service=service, options=options)
    driver.set_page_load_timeout(30)
    try:
        yield driver
    finally:
        driver.quit()


def settled(driver, timeout=20):
    """Waits until the page has answered its newest request and no other is due."""
    time.sleep(0.05)
    WebDriverWait(driver, timeout).until(
        lambda d: d.execute_script(
            "return document.body.dataset.ready !== undefined && !running && !pending"
        )
    )
