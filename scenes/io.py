"""Scene files: YAML, data only.

A scene file is the YAML form of :meth:`scenes.scene.Scene.to_dict`. Loading uses a safe
loader (plain data, no Python objects), checks every field, builds the whole scene and validates
it before returning: a malformed file raises :class:`~planner.exceptions.SceneError` naming the
file and the dotted field (e.g. ``bodies[3].size``), and nothing is half-loaded. Saving writes a
temporary file next to the target and renames it over the target (``os.replace``), so a failed
save never corrupts an existing file.

The package ships one file per named scene (``scenes/<name>.yaml``, see
:func:`scenes.generate.write_packaged_scenes`); :func:`load_named` reads them.
"""

from __future__ import annotations

import os
from importlib import resources
from pathlib import Path

import yaml

from planner.atomic import atomic_write_text
from planner.exceptions import SceneError
from scenes.generators import SCENES
from scenes.scene import Scene

_Loader = getattr(yaml, "CSafeLoader", yaml.SafeLoader)
_Dumper = getattr(yaml, "CSafeDumper", yaml.SafeDumper)


def dump_scene(scene: Scene) -> str:
    """The YAML text of ``scene`` (block style, short lists inline, keys in a fixed order)."""
    return yaml.dump(
        scene.to_dict(), Dumper=_Dumper, sort_keys=False, default_flow_style=None, width=100
    )


def parse_scene(text: str, path: str | None = None) -> Scene:
    """Build a validated scene from YAML ``text``; ``path`` is named in errors."""
    try:
        data = yaml.load(text, Loader=_Loader)  # a safe loader: plain data only
    except yaml.YAMLError as e:
        mark = getattr(e, "problem_mark", None)
        where = f" at line {mark.line + 1}, column {mark.column + 1}" if mark else ""
        reason = f"not valid YAML{where}: {getattr(e, 'problem', None) or e}"
        raise SceneError("(yaml)", reason, path) from None
    return Scene.from_dict(data, path=path)


def load_scene(path: str | os.PathLike) -> Scene:
    """Load and validate the scene file ``path``.

    Raises:
        SceneError: malformed file (names the file and the dotted field).
        OSError: the file cannot be read.
    """
    p = Path(path)
    return parse_scene(p.read_text(encoding="utf-8"), path=str(p))


def save_scene(scene: Scene, path: str | os.PathLike) -> Path:
    """Validate ``scene`` and write it to ``path`` atomically; return the path.

    The text is written to a temporary file in the same folder, flushed to disk, then renamed
    over ``path``; on any failure the temporary file is removed and ``path`` is untouched.
    """
    p = Path(path)
    scene.validate()
    text = dump_scene(scene)
    atomic_write_text(p, text)
    return p


def packaged_path(name: str) -> Path:
    """Path of the packaged scene file of scene ``name`` (one of :data:`SCENES`)."""
    if name not in SCENES:
        raise SceneError("name", f"unknown scene {name!r}; packaged scenes: {', '.join(SCENES)}")
    return Path(str(resources.files("scenes") / f"{name}.yaml"))


def load_named(name: str) -> Scene:
    """Load the packaged scene file of scene ``name`` (e.g. ``"step_ladder"``)."""
    return load_scene(packaged_path(name))
