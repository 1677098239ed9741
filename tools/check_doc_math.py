#!/usr/bin/env python3
"""Checks that the math in granshear's doc comments survives Markdown before KaTeX sees it.

Rustdoc renders doc comments as Markdown (with smart punctuation) and only then does the
KaTeX header (docs/katex-header.html) render `$…$` and `$$…$$`. Markdown would eat
`\\,` (an escaped comma) and every backslash before punctuation, turn `'` into a curly quote, pair `*`/`_` into emphasis and
`\\\\` into `\\`. So:

1. in the sources (`src/**/*.rs`, doc comments `///` and `//!`), no math span may
   contain one of those sequences (write `\\ ` for a thin space, `^{\\prime}` for a prime,
   `^{\\ast}` or `\\ast` for a star);
2. in the generated HTML (`target/doc/granshear`), no math span may contain an `<em>`,
   `<strong>` or a curly quote — what Markdown leaves behind when (1) is missed.

Usage: tools/check_doc_math.py SRC_DIR [DOC_DIR] (exit 1 with a list of the places), or\ntools/check_doc_math.py --fix SRC_DIR (rewrites the spans by the rules of (1)).
"""
import html
import os
import re
import sys

# Inside a math span: what Markdown would change before KaTeX sees it.
FORBIDDEN = [
    (re.compile(r"(?<!\\)\\[!-/:-@\[\]^_`{-~]"),
     "a backslash before punctuation is a Markdown escape (\\, becomes ,): double it (\\\\,)"),
    (re.compile(r"'"), "a straight quote becomes a curly one: write ^{\\prime}"),
    (re.compile(r"(?<!\\)\*"), "a bare * pairs into emphasis: write \\ast"),
]


def doc_blocks(path):
    """Runs of consecutive doc-comment lines of one file, outside ``` fences, each as a
    list of (line number, text)."""
    block, fence = [], False
    with open(path, encoding="utf-8") as f:
        for number, line in enumerate(f, 1):
            m = re.match(r"\s*//[/!] ?(.*)", line)
            if not m:
                if block:
                    yield block
                block, fence = [], False
                continue
            text = m.group(1)
            if text.lstrip().startswith("```"):
                fence = not fence
                continue
            if not fence:
                block.append((number, text))
    if block:
        yield block


def joined(block):
    """The block as one text with inline code masked (same length), and each line's
    (offset, line number)."""
    text, starts = "", []
    for number, line in block:
        starts.append((len(text), number))
        text += re.sub(r"`[^`]*`", lambda m: "\x00" * len(m.group(0)), line) + "\n"
    return text, starts


def math_regions(text):
    """(start, end) of the inside of each `$$…$$` and `$…$` span (display spans may
    cross lines)."""
    for m in re.finditer(r"\$\$(.+?)\$\$|\$([^$\n]+?)\$", text, flags=re.S):
        group = 1 if m.group(1) is not None else 2
        yield m.start(group), m.end(group)


def math_spans(block):
    """The math spans of a block, each with the line it starts on."""
    text, starts = joined(block)
    for a, b in math_regions(text):
        yield max(n for o, n in starts if o <= a), text[a:b]


def repaired(span):
    """The span written so that Markdown passes it through unchanged."""
    span = re.sub(r"(?<!\\)\\([!-/:-@\[\]^_`{-~])", r"\\\\\1", span)
    span = re.sub(r"'+", lambda m: "^{" + "\\prime" * len(m.group(0)) + "}", span)
    return re.sub(r"(?<!\\)\*", r"{\\ast}", span)


def fix_file(path):
    """Rewrites the math of one file's doc comments in place; returns the spans changed."""
    lines = open(path, encoding="utf-8").read().split("\n")
    prefix = {}
    changed = 0
    for block in doc_blocks(path):
        text, starts = joined(block)
        original = "".join(line + "\n" for _, line in block)
        out, last = [], 0
        for a, b in math_regions(text):
            out.append(original[last:a])
            fixed = repaired(original[a:b])
            changed += fixed != original[a:b]
            out.append(fixed)
            last = b
        out.append(original[last:])
        for (number, _), new in zip(block, "".join(out).split("\n")):
            line = lines[number - 1]
            m = re.match(r"(\s*//[/!] ?)", line)
            lines[number - 1] = m.group(1) + new
    open(path, "w", encoding="utf-8").write("\n".join(lines))
    return changed


def check_sources(src):
    problems = []
    for root, _, files in os.walk(src):
        for name in sorted(files):
            if not name.endswith(".rs"):
                continue
            path = os.path.join(root, name)
            for block in doc_blocks(path):
                for number, span in math_spans(block):
                    for pattern, why in FORBIDDEN:
                        if pattern.search(span):
                            problems.append(f"{path}:{number}: ${span.strip()[:70]}$: {why}")
    return problems


def check_html(doc):
    problems = []
    for root, _, files in os.walk(doc):
        for name in files:
            if not name.endswith(".html"):
                continue
            path = os.path.join(root, name)
            text = open(path, encoding="utf-8").read()
            # Math is rendered in the browser, so the HTML still holds the source spans.
            body = re.sub(r"<(pre|code)[^>]*>.*?</\1>", "", text, flags=re.S)
            for span in re.findall(r"\$([^$<>]*(?:<(?:em|strong)>[^$]*)?)\$", body):
                raw = html.unescape(span)
                if "<em>" in span or "<strong>" in span or "’" in raw or "‘" in raw:
                    problems.append(f"{path}: ${raw[:80]}$: Markdown changed this math")
    return problems


def main():
    if sys.argv[1:2] == ["--fix"]:
        total = 0
        for root, _, files in os.walk(sys.argv[2]):
            for name in sorted(files):
                if name.endswith(".rs"):
                    total += fix_file(os.path.join(root, name))
        print(f"doc math: rewrote {total} span(s)")
        return 0
    if len(sys.argv) < 2:
        print(__doc__)
        return 2
    problems = check_sources(sys.argv[1])
    if len(sys.argv) > 2:
        problems += check_html(sys.argv[2])
    for p in problems:
        print(p)
    print(f"doc math: {len(problems)} problem(s)")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
