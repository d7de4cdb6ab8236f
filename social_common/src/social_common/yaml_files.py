"""Reading a YAML file with the file named in every error (the one way the packages read their YAML).

A missing or unparsable file, or one that does not hold a mapping, raises
:class:`~social_common.params.ParameterError` ``"<path>: cannot read <what>: <reason>"`` /
``"<path>: <what> must be a mapping ..."``, so a node or script stops at startup saying which file.
"""
from __future__ import annotations

import dataclasses
from pathlib import Path
from typing import Any, Dict, Optional, Type, TypeVar, Union

import yaml

from social_common.params import ParameterError, from_mapping

T = TypeVar("T")


def read_yaml(path: Union[str, Path], what: str) -> Any:
    """The parsed content of ``path`` (any YAML value; None for an empty file).

    Parameters
    ----------
    path : str or Path
    what : str
        What the file holds, for the error message (e.g. ``"the suite"``).
    """
    path = Path(path)
    try:
        return yaml.safe_load(path.read_text(encoding="utf-8"))
    except (OSError, yaml.YAMLError) as exc:
        raise ParameterError(f"{path}: cannot read {what}: {exc}") from None


def read_yaml_mapping(path: Union[str, Path], what: str, empty_ok: bool = False) -> Dict[str, Any]:
    """The mapping in ``path``; an empty file gives ``{}`` when ``empty_ok`` (else it is refused)."""
    data = read_yaml(path, what)
    if data is None and empty_ok:
        return {}
    if not isinstance(data, dict):
        raise ParameterError(f"{path}: {what} must be a mapping, got {type(data).__name__}")
    return data


def params_from_yaml_subset(cls: Type[T], path: Optional[Union[str, Path]]) -> T:
    """Parameter dataclass ``cls`` from the keys of YAML ``path`` it knows (other keys, e.g. a node's
    own, ignored; the known ones checked by :func:`~social_common.params.from_mapping`); the defaults
    when ``path`` is None. An offline tool reads a node's YAML this way."""
    if path is None:
        return cls()
    data = read_yaml_mapping(path, "parameters", empty_ok=True)
    names = {f.name for f in dataclasses.fields(cls)}
    return from_mapping(cls, {k: v for k, v in data.items() if k in names}, str(path))
