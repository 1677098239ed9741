"""Writes tests/data/colour_distances.json: ΔE*ab (CIE76) of a few colour pairs as a normal,
deuteranope and protanope viewer sees them (Machado, Oliveira & Fernandes 2009, severity 1),
computed by the shared tool ../shared/tools/colours.py. tests/figures.rs checks its own
port of the computation against these numbers before it checks the committed figures.

    python3 tools/reference/colour_distances.py
"""
import json
import pathlib
import sys

ROOT = pathlib.Path(__file__).resolve().parents[2]
# shared/ sits beside the clone (CI), or two levels up from a worktree.
sys.path[:0] = [str(ROOT.parent / "shared" / "tools"), str(ROOT.parent.parent / "shared" / "tools")]
import colours  # noqa: E402

PAIRS = [("#0072B2", "#D55E00"), ("#E69F00", "#D55E00"), ("#009E73", "#CC79A7"),
         ("#1f77b4", "#9467bd"), ("#2ca02c", "#d62728"), ("#56B4E9", "#000000"),
         ("#E69F00", "#56B4E9")]

out = [{"a": a, "b": b, "vision": v, "delta_e": colours.distance(colours.parse(a), colours.parse(b), v)}
       for a, b in PAIRS for v in ("normal", "deuteranopia", "protanopia")]
path = ROOT / "tests" / "data" / "colour_distances.json"
path.write_text(json.dumps({"source": "shared/tools/colours.py", "pairs": out}, indent=1) + "\n")
print(f"wrote {path} ({len(out)} pairs)")
