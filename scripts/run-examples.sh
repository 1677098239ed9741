#!/usr/bin/env bash
# Runs every examples/*.rs with `cargo run --release --example NAME` and no arguments,
# in a fresh temporary folder (TMPDIR, so examples writing to the temp folder write there;
# stdout and stderr kept as NAME.stdout / NAME.stderr). Fails on the first non-zero exit,
# printing that example's stderr. CI calls it from .ci/run.
#   scripts/run-examples.sh
set -euo pipefail
cd "$(dirname "$0")/.."
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
cargo build --release --examples
shopt -s nullglob
examples=(examples/*.rs)
if [ "${#examples[@]}" -eq 0 ]; then
  echo "no examples/*.rs found" >&2
  exit 1
fi
for file in "${examples[@]}"; do
  name="$(basename "$file" .rs)"
  start=$SECONDS
  if ! TMPDIR="$out" cargo run --quiet --release --example "$name" >"$out/$name.stdout" 2>"$out/$name.stderr"; then
    echo "example $name failed:" >&2
    cat "$out/$name.stderr" >&2
    exit 1
  fi
  echo "example $name: ok ($((SECONDS - start)) s, $(wc -l <"$out/$name.stdout") lines of output)"
done
