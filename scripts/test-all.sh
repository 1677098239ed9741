#!/usr/bin/env bash
# The one test command: the Rust tests, then the Python package built and installed into a
# fresh virtual environment and its pytest suite, then every example of the README and of
# docs/ run as written (scripts/check-docs.py, with the venv's Python). Needs cargo and python3 (with venv/pip);
# maturin, numpy, pandas and pytest come from the package index.
#   scripts/test-all.sh            # everything
#   GRANSHEAR_VENV=DIR scripts/test-all.sh   # reuse (or create) the venv in DIR
set -euo pipefail
cd "$(dirname "$0")/.."

echo "== cargo test --release"
cargo test --release

echo "== the Python package: pip install ./python into a venv"
if [ -n "${GRANSHEAR_VENV:-}" ]; then
  venv="$GRANSHEAR_VENV"
else
  # A fresh venv (~200 MB) in a temporary folder, removed however the script ends.
  scratch="$(mktemp -d)"
  trap 'rm -rf "$scratch"' EXIT
  venv="$scratch/venv"
fi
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
[ "$status" -eq 0 ] || exit "$status"

echo "== the examples of the README and docs/, as written"
"$venv/bin/python" scripts/check-docs.py
