"""Atomic file writes: a temporary file in the target's folder, flushed, renamed over it.

A failed or interrupted write leaves either the old file or the new one, never a truncated
file, and removes its temporary file. The new file gets the old file's permissions, or
``0o666`` minus the umask (``mkstemp`` alone would leave ``0o600``).
"""

from __future__ import annotations

import os
import tempfile
from collections.abc import Callable
from pathlib import Path


def _file_mode(path: Path) -> int:
    """Permissions for ``path``: those of the existing file, else 0o666 minus the umask."""
    try:
        return path.stat().st_mode & 0o777
    except FileNotFoundError:
        umask = os.umask(0)
        os.umask(umask)
        return 0o666 & ~umask


def atomic_write(path: str | os.PathLike, write: Callable[[str], object]) -> Path:
    """Let ``write(tmp_path)`` fill a temporary file, then rename it over ``path``.

    Args:
        path: the file to write (its folder is created if needed).
        write: writes the whole content to the temporary path it is given (e.g.
            ``lambda t: torch.save(state, t)``).

    Returns:
        ``path``.
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", dir=path.parent)
    os.close(fd)
    try:
        write(tmp)
        os.chmod(tmp, _file_mode(path))
        fd = os.open(tmp, os.O_RDONLY)
        try:
            os.fsync(fd)
        finally:
            os.close(fd)
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    return path


def atomic_write_text(path: str | os.PathLike, text: str) -> Path:
    """Write ``text`` (UTF-8) to ``path`` atomically (:func:`atomic_write`)."""
    return atomic_write(path, lambda tmp: Path(tmp).write_text(text, encoding="utf-8"))


__all__ = ["atomic_write", "atomic_write_text"]
