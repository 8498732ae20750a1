"""The Python examples of the README and docs/ run as written."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
DOCS = ("README.md", "docs/env.md", "docs/benchmark.md")


def _blocks(name: str) -> list[str]:
    return re.findall(r"```python\n(.*?)```", (ROOT / name).read_text(), flags=re.S)


@pytest.mark.parametrize(("doc", "k"), [(d, k) for d in DOCS for k in range(len(_blocks(d)))])
def test_python_examples_run(doc, k, capsys):
    exec(compile(_blocks(doc)[k], f"{doc}[{k}]", "exec"), {"__name__": "__docs__"})
    assert capsys.readouterr().out.strip()  # every example prints what it shows
