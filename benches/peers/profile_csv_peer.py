"""The profile-writing peer: `granshear profile heap --points 10^6` (compute and stream
CSV or JSON) against pandas writing the same six columns, already in memory, with
`DataFrame.to_csv`, timed in one run, each in turn, best and median of five; peak memory of
the granshear process from /usr/bin/time. Writes reports/profile-peer.md.

Not run by CI. Needs pandas and /usr/bin/time (GNU time). Run from the crate root after
`cargo build --release`:

    python3 benches/peers/profile_csv_peer.py
"""
import io
import os
import statistics
import subprocess
import time

import pandas as pd

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
CLI = os.environ.get("GRANSHEAR_CLI", os.path.join(ROOT, "target", "release", "granshear"))
POINTS = 10**6
RUNS = 5


def granshear_run(fmt):
    """Wall seconds and peak KB of one `granshear profile` writing to /dev/null."""
    args = ["/usr/bin/time", "-f", "%e %M", CLI, "profile", "heap", "--theta", "25",
            "--points", str(POINTS), "--format", fmt]
    with open(os.devnull, "wb") as sink:
        done = subprocess.run(args, stdout=sink, stderr=subprocess.PIPE, check=True, text=True)
    seconds, kilobytes = done.stderr.strip().splitlines()[-1].split()
    return float(seconds), int(kilobytes)


def main():
    # The same six columns, read back from granshear's CSV (not timed).
    csv_text = subprocess.run([CLI, "profile", "heap", "--theta", "25", "--points", str(POINTS)],
                              check=True, capture_output=True, text=True).stdout
    frame = pd.read_csv(io.StringIO(csv_text))
    ours_csv, ours_json, theirs = [], [], []
    for _ in range(RUNS):
        ours_csv.append(granshear_run("csv"))
        ours_json.append(granshear_run("json"))
        start = time.perf_counter()
        with open(os.devnull, "w") as sink:
            frame.to_csv(sink, index=False)
        theirs.append(time.perf_counter() - start)
    load = open("/proc/loadavg").read().split()[0]
    median = statistics.median
    lines = [
        "Written by `python3 benches/peers/profile_csv_peer.py`: a heap profile of 10⁶ points, "
        f"{RUNS} runs each in turn, 1-minute load average {load} at the end; granshear's time is the "
        "whole process (computing the profile and writing it), pandas' only `to_csv` of the same "
        f"six columns already in memory (pandas {pd.__version__}).",
        "",
        "| writer | median | best | peak memory (median) |",
        "|---|---|---|---|",
        f"| `granshear profile --format csv` | {median(s for s, _ in ours_csv):.2f} s | "
        f"{min(s for s, _ in ours_csv):.2f} s | {median(k for _, k in ours_csv) / 1024:.0f} MB |",
        f"| `granshear profile --format json` | {median(s for s, _ in ours_json):.2f} s | "
        f"{min(s for s, _ in ours_json):.2f} s | {median(k for _, k in ours_json) / 1024:.0f} MB |",
        f"| pandas `to_csv`, the same columns | {median(theirs):.2f} s | {min(theirs):.2f} s | — |",
        "",
        f"pandas' `to_csv` over granshear's whole CSV command: {median(theirs) / median(s for s, _ in ours_csv):.1f}× (medians).",
    ]
    text = "\n".join(lines) + "\n"
    with open(os.path.join(ROOT, "reports", "profile-peer.md"), "w") as out:
        out.write(text)
    print(text)


if __name__ == "__main__":
    main()
