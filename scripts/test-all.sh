#!/usr/bin/env bash
# The one test command: the Rust tests, then the Python package built and installed into a
# fresh virtual environment and its pytest suite. Needs cargo and python3 (with venv/pip);
# maturin, numpy, pandas and pytest come from the package index.
#   scripts/test-all.sh            # everything
#   GRANSHEAR_VENV=DIR scripts/test-all.sh   # reuse (or create) the venv in DIR
set -euo pipefail
cd "$(dirname "$0")/.."

echo "== cargo test --release"
cargo test --release

echo "== the Python package: pip install ./python into a venv"
venv="${GRANSHEAR_VENV:-$(mktemp -d)/venv}"
[ -x "$venv/bin/python" ] || python3 -m venv "$venv"
"$venv/bin/python" -m pip install --quiet ./python pytest numpy pandas ipython

echo "== pytest python/tests"
# The CLI the tests compare against is the one cargo test just built.
export GRANSHEAR_CLI="$PWD/target/release/granshear"
status=0
"$venv/bin/python" -m pytest -q -p no:cacheprovider --rootdir python python/tests || status=$?
if [ "$status" -eq 5 ]; then
  echo "pytest collected no tests: that is a failure here" >&2
  exit 1
fi
exit "$status"
