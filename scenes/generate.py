"""Regenerate (or check) the packaged scene files from the generators' defaults.

Usage::

    python -m scenes.generate           # rewrite scenes/<name>.yaml for every named scene
    python -m scenes.generate --check   # exit 1 if a packaged file differs from its generator
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from scenes.generators import SCENES, make_scene
from scenes.io import load_scene, save_scene

PACKAGE_DIR = Path(__file__).resolve().parent


def write_packaged_scenes(directory: str | Path = PACKAGE_DIR) -> list[Path]:
    """Write ``<name>.yaml`` for every name in :data:`SCENES` (default parameters) to
    ``directory``; return the paths written."""
    directory = Path(directory)
    return [save_scene(make_scene(name), directory / f"{name}.yaml") for name in SCENES]


def stale_packaged_scenes(directory: str | Path = PACKAGE_DIR, atol: float = 1e-9) -> list[str]:
    """Names whose file in ``directory`` is missing or differs (beyond ``atol``) from the
    generator's output."""
    stale = []
    for name in SCENES:
        path = Path(directory) / f"{name}.yaml"
        if not path.exists() or not load_scene(path).isclose(make_scene(name), atol=atol):
            stale.append(name)
    return stale


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m scenes.generate", description=__doc__)
    parser.add_argument("--check", action="store_true", help="only compare, write nothing")
    parser.add_argument("--dir", default=str(PACKAGE_DIR), help="output folder")
    args = parser.parse_args(argv)
    if args.check:
        stale = stale_packaged_scenes(args.dir)
        for name in stale:
            print(f"stale: {name}.yaml", file=sys.stderr)
        return 1 if stale else 0
    for path in write_packaged_scenes(args.dir):
        print(f"wrote {path}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
