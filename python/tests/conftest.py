"""Shared fixtures: the repository root, the reference cases, and the `granshear` CLI.

The CLI is the built binary `target/release/granshear` (or `$GRANSHEAR_CLI`); when it is
missing and cargo is on the PATH it is built once (`cargo build --release`), else the tests
that compare against it are skipped with the reason.
"""

import json
import os
import shutil
import subprocess
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
DATA = REPO / "tests" / "data"


def reference_files():
    """(file name, parsed JSON) of every committed reference file with a quantity and cases."""
    found = []
    for path in sorted(DATA.glob("*.json")):
        data = json.loads(path.read_text())
        if isinstance(data, dict) and "quantity" in data and "cases" in data:
            found.append((path.name, data))
    return found


@pytest.fixture(scope="session")
def cli():
    """A function running `granshear ARGS...` and returning (exit code, stdout, stderr)."""
    binary = Path(os.environ.get("GRANSHEAR_CLI", REPO / "target" / "release" / "granshear"))
    if not binary.exists():
        if shutil.which("cargo") is None:
            pytest.skip(f"the granshear CLI is not built at {binary} and cargo is not on the PATH")
        subprocess.run(["cargo", "build", "--release", "--bin", "granshear"], cwd=REPO, check=True)

    def run(*args):
        done = subprocess.run([str(binary), *map(str, args)], capture_output=True, text=True)
        return done.returncode, done.stdout, done.stderr

    return run
