"""Ctrl-C during a long array call: the element loop runs in chunks of at most ~50 ms with
the GIL released, and checks for signals between them, so KeyboardInterrupt arrives within
about a second of SIGINT (it used to wait for the whole call: 14.5 s)."""

import os
import signal
import subprocess
import sys
import textwrap
import time

import pytest

SCRIPT = textwrap.dedent(
    """
    import sys, time
    import numpy as np
    import granshear
    thetas = np.linspace(20.0, 29.7, 2_000_000)
    print("ready", flush=True)
    start = time.perf_counter()
    try:
        granshear.eval("heap-flux", theta=thetas, method=sys.argv[1])
        print("finished", time.perf_counter() - start, flush=True)
    except KeyboardInterrupt:
        print("interrupted", time.perf_counter() - start, flush=True)
    """
)


@pytest.mark.skipif(os.name != "posix", reason="SIGINT to a child process")
def test_sigint_interrupts_a_long_call():
    method = "numeric"  # ~7 µs an angle: 2·10⁶ angles take ~14 s
    child = subprocess.Popen(
        [sys.executable, "-c", SCRIPT, method], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True
    )
    try:
        assert child.stdout.readline().strip() == "ready"
        time.sleep(1.0)
        sent = time.perf_counter()
        child.send_signal(signal.SIGINT)
        out, err = child.communicate(timeout=30)
        waited = time.perf_counter() - sent
    finally:
        if child.poll() is None:
            child.kill()
    word, _ = out.split()
    assert word == "interrupted", (out, err)
    assert waited < 2.0, f"KeyboardInterrupt {waited:.2f} s after SIGINT"
