#!/usr/bin/env python3
"""Screenshots of the explorer for the README and docs/explorer.md: runs `granshear serve`
(target/release/granshear, or $GRANSHEAR) and headless Chromium, and writes
docs/explorer-*.png (or into the folder given as the first argument)."""

import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tests", "browser"))
from driver import ROOT, browser, server, settled  # noqa: E402
from selenium.webdriver.common.by import By  # noqa: E402

# name: (permalink, a value to type into the θ field afterwards, or None)
SHOTS = {
    "explorer-heap": ("/?flow=heap&theta=26&mu=0.4&points=200", None),
    "explorer-chute-mui": ("/?flow=chute&p=3&phi_w=0.55&points=200&overlay=mui", None),
    "explorer-error": ("/?flow=plate&theta=25&h=10&vs=0&points=200&overlay=mui", "35"),
}


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else os.path.join(ROOT, "docs")
    os.makedirs(out, exist_ok=True)
    with server() as base, browser(1400, 1250) as driver:
        for name, (path, typed) in SHOTS.items():
            driver.get(base + path)
            settled(driver)
            if typed is not None:
                field = driver.find_element(By.ID, "in-theta")
                field.clear()
                field.send_keys(typed)
                settled(driver)
            target = os.path.join(out, f"{name}.png")
            driver.save_screenshot(target)
            print(f"wrote {target}")


if __name__ == "__main__":
    main()
