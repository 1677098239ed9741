"""What every example script here shares: matplotlib without a display, the `--out`
argument, and writing the figure as OUT/NAME.png.

The scripts run as `python3 examples/python/NAME.py --out DIR`, so this folder is first
on `sys.path` and `import _common` finds this file.
"""
import argparse
import os

import matplotlib

matplotlib.use("Agg")  # before pyplot: the scripts write files, they open no window
import matplotlib.pyplot as plt  # noqa: E402  (re-exported to the scripts)


def parser(doc):
    """An argument parser described by the first line of the script's docstring `doc`,
    with `--out` (the output folder, default the current one)."""
    result = argparse.ArgumentParser(description=doc.splitlines()[0])
    result.add_argument("--out", default=".", help="output folder")
    return result


def save(fig, out, name):
    """Lays out `fig`, writes it as `out/name` at 120 dpi and says so."""
    fig.tight_layout()
    os.makedirs(out, exist_ok=True)
    path = os.path.join(out, name)
    fig.savefig(path, dpi=120)
    print(f"wrote {path}")
