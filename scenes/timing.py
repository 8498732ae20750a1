"""Print how long building and loading each named scene takes (``python -m scenes.timing``)."""

from __future__ import annotations

import time

from scenes.generators import SCENES, make_scene
from scenes.io import load_named


def _best(fn, repeat: int) -> float:
    best = float("inf")
    for _ in range(repeat):
        t = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - t)
    return best


def main(repeat: int = 3) -> None:
    print(f"{'scene':<16} {'bodies':>6} {'cands':>6} {'build [s]':>10} {'load [s]':>10}")
    for name in SCENES:
        scene = make_scene(name)
        build = _best(lambda name=name: make_scene(name), repeat)
        load = _best(lambda name=name: load_named(name), repeat)
        print(
            f"{name:<16} {len(scene.bodies):>6} {len(scene.candidates):>6} "
            f"{build:>10.4f} {load:>10.4f}"
        )


if __name__ == "__main__":
    main()
