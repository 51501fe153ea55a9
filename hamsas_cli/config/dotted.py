"""Dotted keys of a config dump: reading one, setting one, and ``--set KEY.PATH=VALUE``.

A config dump is the plain mapping a parameter file reads to (lists of variants and
elements indexed by number: ``ip_variants.0.frequency_hz``). Setting a key checks only that
the path exists; :func:`hamsas_cli.config.parameters.validate` then refuses what the schema
does not accept, with its suggestion.

Pure: mappings in, mappings out (or a one-line ConfigError).
"""

from __future__ import annotations

import contextlib
import copy
from collections.abc import Sequence
from typing import Any

from hamsas_cli.config.types import IP_FREQUENCY
from hamsas_cli.config.yaml_text import format_value, load_yaml, shortened
from hamsas_cli.errors import ConfigError


def apply_overrides(data: dict[str, Any], overrides: Sequence[str], source: str) -> dict[str, Any]:
    """Apply dotted ``key.path=value`` overrides (value parsed as YAML) to a copy of ``data``.

    A value that is not valid YAML (or beyond the loader's limits) is a one-line
    ConfigError naming the ``--set`` item; ``source`` (the file) is kept for the caller's
    :func:`~hamsas_cli.config.parameters.validate`.
    """
    data = copy.deepcopy(data)
    for item in overrides:
        if "=" not in item:
            raise ConfigError(f"--set {format_value(item)}: expected KEY.PATH=VALUE (use "
                              "KEY=VALUE, no space)")
        key, _, raw = item.partition("=")
        where = f"--set {shortened(item)}"
        value = load_yaml(raw, where, "expected a YAML value, e.g. 0.03, [1, 1, 1, 1], "
                          "viscous or '1e3' for a string")
        if key.strip() == IP_FREQUENCY_KEY:
            data["ip_variants"] = [ip_variant(value, f"--set {IP_FREQUENCY_KEY}")]
            continue
        set_dotted(data, key.strip(), value, f"--set {shortened(key.strip())}")
    return data


IP_FREQUENCY_KEY = "ip.frequency_hz"
"""``--set ip.frequency_hz=F``: the IP tuning, as ``--ip-freq F`` (one variant, named for
``F``); the config's key is ``ip_variants.<i>.frequency_hz``."""


def ip_variant(value: Any, where: str) -> dict[str, Any]:
    """The variant ``{name, frequency_hz}`` of an IP frequency given as ``value``, or one line."""
    if isinstance(value, bool) or not isinstance(value, int | float):
        raise ConfigError(f"{where} = {format_value(value)}: expected a number [Hz]")
    f = IP_FREQUENCY.check(where, float(value))
    return {"name": variant_name(f), "frequency_hz": f}


def _index(node: Any, part: str) -> int | None:
    """``part`` as an index into the list ``node`` (None if it is not one)."""
    if isinstance(node, list) and part.isascii() and part.isdigit() and int(part) < len(node):
        return int(part)
    return None


def _walk(data: Any, parts: Sequence[str], where: str) -> Any:
    """The node of a config dump at the path ``parts`` (list indices as numbers)."""
    node = data
    for i, part in enumerate(parts):
        index = _index(node, part)
        if index is not None:
            node = node[index]
        elif isinstance(node, dict) and part in node:
            node = node[part]
        else:
            missing = shortened(".".join(parts[: i + 1]))
            raise ConfigError(f"{where}: no key '{missing}' in the configuration")
    return node


def get_dotted(data: dict[str, Any], key: str, where: str = "") -> Any:
    """The value at the dotted ``key`` of a config dump (list indices as numbers)."""
    return _walk(data, key.split("."), where or key)


def set_dotted(data: dict[str, Any], key: str, value: Any, where: str) -> None:
    """Set the dotted ``key`` (list indices as numbers) of a config dump, in place.

    The one walker of dotted keys (``--set``, :func:`hamsas_cli.config.edits.with_values`).
    A missing intermediate key is a ConfigError naming it; an unknown last key is left for
    :func:`~hamsas_cli.config.parameters.validate` to refuse (with its suggestion). A new
    ``ip_variants.<i>.frequency_hz`` renames the variant if its name was the one derived
    from its old frequency (:class:`~hamsas_cli.config.parameters.IPVariant`: the name must
    not lie).
    """
    *path, last = key.split(".")
    node = _walk(data, path, where)
    index = _index(node, last)
    if index is not None:
        node[index] = value
    elif isinstance(node, dict):
        if path[:1] == ["ip_variants"] and len(path) == 2 and last == "frequency_hz":
            _rename_variant(node, value)
        node[last] = value  # unknown keys are then rejected by validate()
    elif isinstance(node, list):
        raise ConfigError(f"{where}: '{shortened(last)}': expected an index 0-{len(node) - 1} "
                          f"(a list of {len(node)})")
    else:
        raise ConfigError(f"{where}: '{shortened(last)}' cannot follow a value "
                          f"({format_value(node)}): expected a key of a mapping")


def variant_name(frequency_hz: float) -> str:
    """Conventional variant name for an IP frequency, e.g. 0.03 -> ``ip30mhz``."""
    return f"ip{frequency_hz * 1e3:g}mhz".replace(".", "p").replace("+", "")


def _rename_variant(variant: dict[str, Any], frequency_hz: Any) -> None:
    """Give ``variant`` the name of ``frequency_hz`` if it had the one of its old frequency."""
    with contextlib.suppress(TypeError, OverflowError):  # not numbers: validate() refuses
        if variant.get("name") == variant_name(variant.get("frequency_hz")):
            variant["name"] = variant_name(frequency_hz)

