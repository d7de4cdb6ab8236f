"""Typed reading of world/scenario YAML with errors that name the file, the key and the reason.

A :class:`Fields` wraps one mapping at a dotted key path (``pedestrians[2].waypoints``); every accessor
either returns a checked value or raises :class:`WorldFileError` ``"<file>: <key>: <reason>"``.
"""
from __future__ import annotations

import math
from pathlib import Path
from typing import Any, Iterable, List, Mapping, Optional

import numpy as np
import yaml

_MISSING = object()
#: Pass as ``default`` to make a key required (the same as giving no default).
REQUIRED = _MISSING


class WorldFileError(ValueError):
    """A world or scenario file is missing, unreadable or malformed; the message names file and key."""

    def __init__(self, file: str, key: str, reason: str) -> None:
        self.file, self.key, self.reason = file, key, reason
        super().__init__(f"{file}: {key or '<top level>'}: {reason}")


def read_yaml_file(path: Path) -> Mapping[str, Any]:
    """Parse ``path`` as a YAML mapping, turning I/O and syntax errors into :class:`WorldFileError`."""
    try:
        text = Path(path).read_text(encoding="utf-8")
    except OSError as exc:
        raise WorldFileError(str(path), "", f"cannot read file ({exc.strerror or exc})") from None
    try:
        data = yaml.safe_load(text)
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f" at line {mark.line + 1}, column {mark.column + 1}" if mark is not None else ""
        raise WorldFileError(str(path), "", f"invalid YAML{where}: {getattr(exc, 'problem', exc)}") from None
    if not isinstance(data, Mapping):
        raise WorldFileError(str(path), "", f"top level must be a mapping, got {type(data).__name__}")
    return data


class Fields:
    """Checked access to a YAML mapping located at ``key`` in ``file``.

    Parameters
    ----------
    data : mapping
        The YAML mapping.
    file : str
        File name for error messages.
    key : str
        Dotted key path of ``data`` inside the file ('' for the top level).
    """

    def __init__(self, data: Any, file: str, key: str = "") -> None:
        if not isinstance(data, Mapping):
            raise WorldFileError(file, key, f"must be a mapping, got {type(data).__name__}")
        self.data, self.file, self.key = data, file, key
        self._used: set[str] = set()

    def path(self, name: str) -> str:
        """Dotted key path of child ``name``."""
        return f"{self.key}.{name}" if self.key else name

    def error(self, name: str, reason: str) -> WorldFileError:
        """An error about child ``name`` ('' for this mapping itself)."""
        return WorldFileError(self.file, self.path(name) if name else self.key, reason)

    def has(self, name: str) -> bool:
        return name in self.data

    def raw(self, name: str, default: Any = _MISSING) -> Any:
        """The unchecked value of ``name``; required when no default is given."""
        self._used.add(name)
        if name not in self.data:
            if default is _MISSING:
                raise self.error(name, "required key is missing")
            return default
        return self.data[name]

    def sub(self, name: str, default: Any = _MISSING) -> "Fields":
        """Child mapping ``name`` as :class:`Fields` (an empty mapping when absent and defaulted)."""
        return Fields(self.raw(name, default), self.file, self.path(name))

    def number(self, name: str, default: Any = _MISSING, *, minimum: Optional[float] = None,
               maximum: Optional[float] = None, positive: bool = False) -> float:
        value = self.raw(name, default)
        return check_number(value, self.file, self.path(name), minimum=minimum, maximum=maximum,
                            positive=positive)

    def integer(self, name: str, default: Any = _MISSING, *, minimum: Optional[int] = None) -> int:
        value = self.raw(name, default)
        if isinstance(value, bool) or not isinstance(value, int):
            raise self.error(name, f"must be an integer, got {value!r}")
        if minimum is not None and value < minimum:
            raise self.error(name, f"must be >= {minimum}, got {value}")
        return value

    def boolean(self, name: str, default: Any = _MISSING) -> bool:
        value = self.raw(name, default)
        if not isinstance(value, bool):
            raise self.error(name, f"must be true or false, got {value!r}")
        return value

    def string(self, name: str, default: Any = _MISSING, *, choices: Optional[Iterable[str]] = None) -> str:
        value = self.raw(name, default)
        if not isinstance(value, str):
            raise self.error(name, f"must be a string, got {value!r}")
        if choices is not None and value not in set(choices):
            raise self.error(name, f"must be one of {', '.join(sorted(choices))}, got {value!r}")
        return value

    def point(self, name: str, default: Any = _MISSING) -> np.ndarray:
        return check_vector(self.raw(name, default), 2, self.file, self.path(name))

    def vector(self, name: str, size: int, default: Any = _MISSING) -> np.ndarray:
        return check_vector(self.raw(name, default), size, self.file, self.path(name))

    def items(self, name: str) -> List[Any]:
        """A list value (empty when the key is absent)."""
        value = self.raw(name, [])
        if value is None:
            return []
        if not isinstance(value, list):
            raise self.error(name, f"must be a list, got {type(value).__name__}")
        return value

    def refuse_unknown(self) -> None:
        """Raise on keys that no accessor asked for (typos must not be silently ignored)."""
        unknown = sorted(str(k) for k in self.data if k not in self._used)
        if unknown:
            raise self.error(unknown[0], f"unknown key (known here: {', '.join(sorted(self._used)) or 'none'})")


def check_number(value: Any, file: str, key: str, *, minimum: Optional[float] = None,
                 maximum: Optional[float] = None, positive: bool = False) -> float:
    """``value`` as a finite float within the bounds, else :class:`WorldFileError`."""
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise WorldFileError(file, key, f"must be a finite number, got {value!r}")
    value = float(value)
    if positive and value <= 0.0:
        raise WorldFileError(file, key, f"must be > 0, got {value}")
    if minimum is not None and value < minimum:
        raise WorldFileError(file, key, f"must be >= {minimum}, got {value}")
    if maximum is not None and value > maximum:
        raise WorldFileError(file, key, f"must be <= {maximum}, got {value}")
    return value


def check_vector(value: Any, size: int, file: str, key: str) -> np.ndarray:
    """``value`` as a float array of ``size`` finite numbers."""
    if not isinstance(value, (list, tuple)) or len(value) != size:
        raise WorldFileError(file, key, f"must be a list of {size} numbers, got {value!r}")
    return np.array([check_number(v, file, f"{key}[{i}]") for i, v in enumerate(value)])


def check_points(value: Any, min_count: int, file: str, key: str) -> np.ndarray:
    """``value`` as an (N, 2) array of points with N >= ``min_count``."""
    if not isinstance(value, list):
        raise WorldFileError(file, key, f"must be a list of [x, y] points, got {value!r}")
    if len(value) < min_count:
        raise WorldFileError(file, key, f"needs at least {min_count} points, got {len(value)}")
    return np.array([check_vector(p, 2, file, f"{key}[{i}]") for i, p in enumerate(value)]).reshape(-1, 2)
