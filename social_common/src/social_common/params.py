"""Loading parameter dataclasses from mappings (ROS parameter dicts or YAML) with strict checking.

Every core keeps its parameters in a frozen dataclass with defaults and a ``validate()`` method that
raises :class:`ParameterError` naming the offending key. :func:`from_mapping` refuses unknown keys, so a
typo in a YAML file stops the node at startup instead of being silently ignored.
"""
from __future__ import annotations

import dataclasses
from typing import Any, Mapping, Type, TypeVar

T = TypeVar("T")


class ParameterError(ValueError):
    """A parameter is unknown, of the wrong type or out of range; the message names it."""


def from_mapping(cls: Type[T], mapping: Mapping[str, Any] | None, context: str = "") -> T:
    """Build dataclass ``cls`` from ``mapping`` (missing keys take defaults), then validate it.

    Parameters
    ----------
    cls : dataclass type
        Must define ``validate(self)`` raising :class:`ParameterError`.
    mapping : mapping or None
        Parameter values by field name.
    context : str
        Prefix for error messages, e.g. the ROS namespace ``/leg_detector``.
    """
    mapping = dict(mapping or {})
    names = {f.name: f for f in dataclasses.fields(cls)}
    prefix = f"{context}/" if context and not context.endswith("/") else context
    unknown = sorted(set(mapping) - set(names))
    if unknown:
        raise ParameterError(
            f"unknown parameter(s) {', '.join(prefix + k for k in unknown)}; "
            f"known: {', '.join(sorted(names))}")
    kwargs = {}
    for key, value in mapping.items():
        default = names[key].default
        if isinstance(default, bool) and not isinstance(value, bool):
            raise ParameterError(f"parameter {prefix}{key} must be a bool, got {value!r}")
        if isinstance(default, (int, float)) and not isinstance(default, bool):
            if isinstance(value, bool) or not isinstance(value, (int, float)):
                raise ParameterError(f"parameter {prefix}{key} must be a number, got {value!r}")
            value = type(default)(value) if isinstance(default, float) else value
        kwargs[key] = value
    obj = cls(**kwargs)
    try:
        obj.validate()  # type: ignore[attr-defined]
    except ParameterError as exc:
        raise ParameterError(f"{prefix}{exc}" if prefix else str(exc)) from None
    return obj


def require(condition: bool, name: str, message: str) -> None:
    """Raise :class:`ParameterError` ``"<name> <message>"`` unless ``condition`` holds."""
    if not condition:
        raise ParameterError(f"{name} {message}")


def topic_name_problem(key: str, resolved: str, namespace: str) -> "str | None":
    """Why the resolved topic name ``resolved`` of the node's topic ``key`` cannot be used, or None.

    An empty name, or one that resolves to a bare namespace (``/`` or the node's own namespace,
    e.g. after remapping a topic or setting a ``*_topic`` parameter to ``''``), would make the node
    talk to a topic nobody publishes; it is refused at startup instead.
    """
    ns = "/" + namespace.strip("/")
    name = (resolved or "").rstrip("/")
    if not name or name == ns.rstrip("/") or not name.strip("/"):
        return (f"topic {key} resolves to {resolved!r} (empty or a bare namespace): remap it to a "
                "real topic name")
    return None
