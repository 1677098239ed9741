#!/usr/bin/env python3
"""Runs every example of the README and of docs/ as written, so that none can drift.

    scripts/check-docs.py [FILE.md ...]     # default: README.md, python/README.md, docs/*.md

What it runs, block by block in each file's order (fenced blocks only: an indented code
block is refused, since neither this script nor rustdoc could tell what it is):

- ```sh: with bash (`set -euo pipefail`) from the repository root, with the `granshear`
  of `target/release/` first on PATH (`cargo test --release` builds it; `cargo` commands
  run as written). Files a block writes there (`heap.csv`, `figs/`) are kept for the
  blocks after it, then removed; a block that changes a tracked file fails.
- ```toml whose first line is `# file: NAME`: written to NAME for the blocks after it;
  any other TOML block must parse.
- ```python: executed in one namespace per file, in this interpreter (run it with the
  Python that has the package installed: scripts/test-all.sh uses its venv).
- ```rust: compiled and run by `cargo test --doc`: src/lib.rs includes every file that
  has one (checked here).
- ```text, ```json, ```csv, ```console: output shown to the reader, not run.

A block whose first line is `# (not run by the docs test: REASON)` is skipped, visibly:
the reader sees the marker, and this script lists every skipped block with its reason.
Exit 0 when every block ran, 1 at the first failure (its file, line and output).
"""
import os
import re
import subprocess
import sys
import time
import tomllib
import traceback
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
SKIP = re.compile(r"^# \(not run by the docs test: (.+)\)$")
FENCE = re.compile(r"^```(\S*)[^\n]*\n(.*?)^```[ \t]*$", re.S | re.M)
SHOWN = {"text", "json", "csv", "console"}
TIMEOUT = 600


def default_files():
    return [REPO / "README.md", REPO / "python" / "README.md"] + sorted((REPO / "docs").glob("*.md"))


def indented_blocks(text):
    """Line numbers of indented code blocks (4 spaces after a blank line, outside fences)."""
    found, fenced, previous_blank = [], False, True
    for number, line in enumerate(text.splitlines(), 1):
        if line.startswith("```"):
            fenced = not fenced
        elif not fenced and previous_blank and line.startswith("    ") and line.strip():
            found.append(number)
        previous_blank = not line.strip()
    return found


def untracked():
    """Paths git does not track under the repository (ignored ones included, collapsed)."""
    out = subprocess.run(
        ["git", "status", "--porcelain", "--ignored", "--untracked-files=normal"],
        cwd=REPO, capture_output=True, text=True, check=True,
    ).stdout
    return {line[3:] for line in out.splitlines() if line[:2] in ("??", "!!")}


def tracked_state():
    return subprocess.run(["git", "diff", "--binary"], cwd=REPO, capture_output=True, check=True).stdout


def rust_doctest_files():
    lib = (REPO / "src" / "lib.rs").read_text(encoding="utf-8")
    return {REPO / m for m in re.findall(r'include_str!\("\.\./([^"]+)"\)', lib)}


def run_sh(code, env):
    return subprocess.run(["bash", "-c", "set -euo pipefail\n" + code], cwd=REPO, env=env,
                          capture_output=True, text=True, timeout=TIMEOUT)


def main(argv):
    files = [Path(a).resolve() for a in argv] or default_files()
    env = dict(os.environ)
    env["PATH"] = f"{REPO / 'target' / 'release'}{os.pathsep}{env.get('PATH', '')}"
    before, state = untracked(), tracked_state()
    doctested = rust_doctest_files()
    ran, skipped, failure = 0, [], None
    try:
        for path in files:
            text = path.read_text(encoding="utf-8")
            name = path.relative_to(REPO).as_posix()
            if indented_blocks(text):
                failure = f"{name}:{indented_blocks(text)[0]}: an indented code block; fence it with its language"
                break
            namespace = {"__name__": "__docs__"}
            for match in FENCE.finditer(text):
                kind, code = match.group(1), match.group(2)
                line = text.count("\n", 0, match.start()) + 1
                where = f"{name}:{line}"
                first = code.splitlines()[0] if code.strip() else ""
                skip = SKIP.match(first)
                if skip:
                    skipped.append((where, kind, skip.group(1)))
                    continue
                start = time.monotonic()
                if kind in SHOWN:
                    continue
                if kind == "sh":
                    result = run_sh(code, env)
                    if result.returncode != 0:
                        failure = f"{where}: exit {result.returncode}\n{result.stdout[-3000:]}{result.stderr[-3000:]}"
                        break
                elif kind == "toml":
                    target = re.match(r"^# file: (\S+)$", first)
                    try:
                        tomllib.loads(code)
                    except tomllib.TOMLDecodeError as error:
                        failure = f"{where}: the TOML does not parse: {error}"
                        break
                    if target:
                        (REPO / target.group(1)).write_text(code, encoding="utf-8")
                elif kind == "python":
                    cwd = os.getcwd()
                    os.chdir(REPO)
                    try:
                        exec(compile(code, where, "exec"), namespace)
                    except Exception:  # noqa: BLE001 (any failure of the example is reported)
                        failure = f"{where}:\n{traceback.format_exc()}"
                        break
                    finally:
                        os.chdir(cwd)
                elif kind == "rust":
                    if path not in doctested:
                        failure = f"{where}: a rust block, but src/lib.rs does not include {name} as doctests"
                        break
                    print(f"{where} rust: run by cargo test --doc")
                    ran += 1
                    continue
                else:
                    failure = f"{where}: a ```{kind or '(no language)'} block; use sh, toml, python, rust or text"
                    break
                ran += 1
                print(f"{where} {kind}: ok ({time.monotonic() - start:.1f} s)")
            if failure:
                break
    finally:
        for leftover in sorted(untracked() - before):
            target = REPO / leftover
            if target.is_dir():
                subprocess.run(["rm", "-rf", str(target)], check=True)
            elif target.exists():
                target.unlink()
    if failure is None and tracked_state() != state:
        failure = "the examples changed tracked files (git diff shows which)"
    print(f"\n{ran} blocks ran; {len(skipped)} not run by the docs test:")
    for where, kind, reason in skipped:
        print(f"  {where} {kind}: {reason}")
    if failure:
        print(f"\nFAILED {failure}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
