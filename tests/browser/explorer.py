#!/usr/bin/env python3
"""The explorer in a real browser (headless Debian Chromium through chromedriver):

1. a permalink restores its state, and the value table shows the CLI's numbers;
2. moving the θ slider (arrow keys on it) changes the figure, and the table follows to the
   CLI's numbers at the new θ;
3. a value that is not a number, and one out of range, show the CLI's one-line message;
4. every flow of /api/flows opens at its start values with a figure, a table and no error.

Run by .ci/run after `cargo build --release`: `python3 tests/browser/explorer.py`; bounded
(every wait times out within 20 s, the whole run takes seconds). Exit 0 when it passes.
"""

import json
import os
import subprocess
import sys
import urllib.request

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from driver import BINARY, browser, server, settled  # noqa: E402
from selenium.webdriver.common.by import By  # noqa: E402
from selenium.webdriver.common.keys import Keys  # noqa: E402


def cli(*args):
    """The CLI's stdout, or its one-line message (exit 2) without `granshear: `."""
    out = subprocess.run([BINARY, *args], capture_output=True, text=True, timeout=60)
    if out.returncode == 0:
        return out.stdout
    assert out.returncode == 2, out
    return out.stderr.strip().removeprefix("granshear: ")


def table_value(driver, quantity):
    cell = driver.find_element(By.CSS_SELECTOR, f'#quantities tr[data-quantity="{quantity}"] td.value')
    return float(cell.get_attribute("data-value"))


def cli_value(quantity, theta, mu):
    return json.loads(cli("eval", quantity, "--theta", theta, "--mu", mu, "--json"))["value"]


def main():
    with server() as base, browser() as driver:
        # 1. A permalink: its state is restored, and the table shows the CLI's numbers.
        driver.get(f"{base}/?flow=heap&theta=27&mu=0.4&points=200")
        settled(driver)
        field = driver.find_element(By.ID, "in-theta")
        assert field.get_attribute("value") == "27", field.get_attribute("value")
        assert driver.find_element(By.ID, "in-mu").get_attribute("value") == "0.4"
        for q in ["heap-flux", "heap-thickness", "heap-surface-velocity"]:
            assert table_value(driver, q) == cli_value(q, "27", "0.4"), q
        assert driver.find_element(By.ID, "error").get_attribute("hidden") is not None
        figure_before = driver.find_element(By.ID, "figure").get_attribute("innerHTML")
        assert figure_before.startswith("<svg"), figure_before[:80]
        command = driver.find_element(By.ID, "cmd-cli").text
        assert command == "granshear profile heap --theta 27 --mu 0.4 --points 200", command

        # 2. Move the θ slider: the figure and the table change to the CLI's numbers.
        slider = driver.find_element(By.CSS_SELECTOR, 'input[type=range][data-for="theta"]')
        slider.send_keys(*([Keys.ARROW_RIGHT] * 40))
        settled(driver)
        theta = field.get_attribute("value")
        assert float(theta) > 27, theta
        assert f"theta={theta}" in driver.current_url, driver.current_url
        figure_after = driver.find_element(By.ID, "figure").get_attribute("innerHTML")
        assert figure_after != figure_before, "the figure did not change"
        flux = table_value(driver, "heap-flux")
        assert flux == cli_value("heap-flux", theta, "0.4"), (flux, theta)

        # 3. Bad values show the CLI's message.
        field.clear()
        field.send_keys("abc")
        settled(driver)
        error = driver.find_element(By.ID, "error")
        assert error.is_displayed() and "theta" in error.text and "not a number" in error.text, error.text
        field.clear()
        field.send_keys("40")
        settled(driver)
        expected = cli("profile", "heap", "--theta", "40", "--mu", "0.4", "--points", "200")
        assert error.text == expected, (error.text, expected)
        assert "invalid" in driver.find_element(By.CSS_SELECTOR, '.control[data-name="theta"]').get_attribute("class")

        # 4. Every flow the registry serves opens with a figure and its table.
        flows = json.loads(urllib.request.urlopen(f"{base}/api/flows", timeout=10).read())["flows"]
        for flow in flows:
            driver.get(f"{base}/?flow={flow['name']}")
            settled(driver)
            error = driver.find_element(By.ID, "error")
            assert not error.is_displayed(), (flow["name"], error.text)
            svg = driver.find_element(By.ID, "figure").get_attribute("innerHTML")
            assert svg.startswith("<svg"), flow["name"]
            rows = driver.find_elements(By.CSS_SELECTOR, "#quantities tbody tr")
            assert len(rows) == len(flow["quantities"]), (flow["name"], len(rows))
    print(f"browser test: permalink, slider, bad input and {len(flows)} flows as the CLI gives them")


if __name__ == "__main__":
    main()
