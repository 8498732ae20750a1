"""The wheel a user gets from ``pip install`` carries the data the code loads at run time."""

from __future__ import annotations

import shutil
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def wheel_names(tmp_path_factory) -> set[str]:
    """Names in the wheel built from a copy of the tracked files (a build in the working tree
    would reuse its ``build/`` and ``*.egg-info`` leftovers and could hide a missing entry)."""
    if not (ROOT / ".git").exists():
        pytest.skip("not a git checkout: no list of tracked files")
    src, out = tmp_path_factory.mktemp("src"), tmp_path_factory.mktemp("wheel")
    tracked = subprocess.run(
        ["git", "ls-files", "-z"], cwd=ROOT, check=True, capture_output=True
    ).stdout.split(b"\0")
    for name in filter(None, (t.decode() for t in tracked)):
        if (ROOT / name).is_file():
            (src / name).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(ROOT / name, src / name)
    cmd = [sys.executable, "-m", "pip", "wheel", "-q", "--no-deps", "--no-build-isolation"]
    subprocess.run([*cmd, "-w", str(out), str(src)], check=True, capture_output=True)
    (whl,) = out.glob("brlv_gym-*.whl")
    with zipfile.ZipFile(whl) as z:
        return set(z.namelist())


def test_wheel_ships_scenes_and_policies(wheel_names):
    for yaml in sorted((ROOT / "scenes").glob("*.yaml")):
        assert f"scenes/{yaml.name}" in wheel_names
    policies = sorted(p for p in (ROOT / "agents" / "policies").rglob("*") if p.is_file())
    assert policies, "no shipped policy in the repository"
    for p in policies:
        assert p.relative_to(ROOT).as_posix() in wheel_names
    assert not any(n.startswith(("tests/", "bench/", ".venv/")) for n in wheel_names)
