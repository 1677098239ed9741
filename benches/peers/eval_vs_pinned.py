#!/usr/bin/env python3
"""The eval path now against a pinned earlier build, side by side in one run.

The front-door issue's regression check: `granshear eval … --json --repeat N` of this
build and of a build of the pinned commit (a1081f7, the last version before the registry),
interleaved round by round, best of ROUNDS per side, and the ratio now/pinned. Limits:
1.15 for closed forms, 1.5 for numeric values. Absolute times swing ±30 % on this machine;
the ratio of two interleaved runs does not.

    git worktree add /tmp/pin a1081f7 && (cd /tmp/pin && cargo build --release --bin granshear)
    cargo build --release --bin granshear
    python3 benches/peers/eval_vs_pinned.py target/release/granshear /tmp/pin/target/release/granshear [ROUNDS]

Prints the table and writes it to reports/eval-vs-pinned.md; exits 1 if a ratio is above
its limit.
"""

import json
import os
import subprocess
import sys

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))

# (arguments of `granshear eval`, calls per timing, limit of now/pinned)
CASES = [
    ("heap-flux --theta 25", 2_000_000, 1.15),
    ("heap-thickness --theta 25", 5_000_000, 1.15),
    ("gravity-phi-top --h 60 --phi0 0.6 --s 0.9", 500_000, 1.15),
    ("heap-flux --theta 25 --method numeric", 200_000, 1.5),
    ("chute-velocity-jump --p 3 --phi-w 0.55", 200_000, 1.5),
]


def seconds_per_call(exe: str, args: str, repeat: int) -> float:
    command = [exe, "eval", *args.split(), "--json", "--repeat", str(repeat)]
    out = subprocess.run(command, capture_output=True, text=True, check=True).stdout
    return json.loads(out)["seconds_per_call"]


def main() -> int:
    if len(sys.argv) < 3:
        print(__doc__, file=sys.stderr)
        return 2
    now, pinned = sys.argv[1], sys.argv[2]
    rounds = int(sys.argv[3]) if len(sys.argv) > 3 else 3
    rows = ["| quantity | now | pinned | ratio | limit | met |", "|---|---|---|---|---|---|"]
    missed = 0
    for args, repeat, limit in CASES:
        best = {"now": float("inf"), "pinned": float("inf")}
        for _ in range(rounds):
            for side, exe in (("now", now), ("pinned", pinned)):
                best[side] = min(best[side], seconds_per_call(exe, args, repeat))
        ratio = best["now"] / best["pinned"]
        met = ratio <= limit
        missed += not met
        rows.append(
            f"| `{args}` | {best['now'] * 1e9:.0f} ns | {best['pinned'] * 1e9:.0f} ns "
            f"| {ratio:.2f}× | {limit}× | {'yes' if met else 'NO'} |"
        )
    print("\n".join(rows))
    commit = subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=ROOT, capture_output=True, text=True)
    dirty = subprocess.run(["git", "status", "--porcelain", "--untracked-files=no"], cwd=ROOT, capture_output=True, text=True)
    head = commit.stdout.strip() + (" plus uncommitted changes" if dirty.stdout.strip() else "")
    load = os.getloadavg()[0]
    text = (
        "# The eval path against the pinned build a1081f7\n\n"
        "Written by `python3 benches/peers/eval_vs_pinned.py`: `granshear eval … --json --repeat N` of this "
        f"build (commit {head}) and of a build of a1081f7 (the last version before the registry), "
        f"interleaved, best of {rounds} rounds each; 2 cores, 1-minute load average {load:.2f} when it ended. "
        "Limits: 1.15× for closed forms, 1.5× for numeric values.\n\n" + "\n".join(rows) + "\n"
    )
    with open(os.path.join(ROOT, "reports", "eval-vs-pinned.md"), "w", encoding="utf-8") as out:
        out.write(text)
    return 1 if missed else 0


if __name__ == "__main__":
    sys.exit(main())
