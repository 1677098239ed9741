"""Every ```python block of README.md and python/README.md runs as written (in order, one
namespace per file), so the examples cannot drift from the package."""

import re
import warnings

import pytest

from conftest import REPO

FILES = [REPO / "README.md", REPO / "python" / "README.md"]


def blocks(path):
    return re.findall(r"```python\n(.*?)```", path.read_text(encoding="utf-8"), flags=re.S)


@pytest.mark.parametrize("path", FILES, ids=[p.relative_to(REPO).as_posix() for p in FILES])
def test_readme_python_blocks_run(path, capsys):
    found = blocks(path)
    assert found, f"no python block in {path}"
    namespace = {}
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        for code in found:
            exec(compile(code, str(path), "exec"), namespace)
