"""Strict reading of YAML text: numbers as floats, bounded in depth, aliases and size, no
key given twice, and the one-line error text of every config-like input (a parameter file,
a tolerance file, a measurement set).

Every failure raises :class:`~hamsas_cli.errors.ConfigError` with one line:
``<source>: line L, column C: <problem> (<expected>)``.
"""

from __future__ import annotations

import re
import reprlib
from typing import Any

import yaml

from hamsas_cli.errors import ConfigError

MAX_DEPTH = 50
"""Deepest nesting of mappings and lists a YAML input may have (the baseline: 4)."""

MAX_ALIASES = 1000
"""Most alias uses (``*name``) in one YAML input (the baseline: none)."""

MAX_NODES = 100_000
"""Most nodes a YAML input may expand to, aliases expanded (the baseline: ~250); a
"billion laughs" file of a few KB expands to 10^9 and is refused while it is read."""

MAX_YAML_BYTES = 1_000_000
"""Largest YAML input file [bytes] (the baseline: ~8 KB)."""

MAX_SHOWN = 80
"""Longest value (or key) an error line shows; the rest is cut to ``...``."""


class _Refused(Exception):
    """A YAML input beyond a resource limit or with a duplicate key (a one-line error)."""

    def __init__(self, problem: str, mark: Any = None) -> None:
        super().__init__(problem)
        self.problem = problem
        self.mark = mark


class _FloatSafeLoader(yaml.SafeLoader):
    """SafeLoader that reads ``1e4`` and ``.inf`` style numbers as floats, within limits.

    PyYAML follows YAML 1.1, where ``1e4`` (no dot) is a *string*; pygwinc
    installs the same resolver for the same reason. While composing, it refuses nesting
    deeper than :data:`MAX_DEPTH`, more than :data:`MAX_ALIASES` aliases, a document
    that expands to more than :data:`MAX_NODES` nodes, and an alias inside its own
    anchor (a recursive structure); once composed, a key given twice in a mapping.
    """

    def __init__(self, stream: str) -> None:
        super().__init__(stream)
        self._depth = 0
        self._aliases = 0
        self._sizes: dict[int, int] = {}  # id(node) -> its node count, aliases expanded

    def compose_node(self, parent: Any, index: Any) -> Any:
        event = self.peek_event()
        if isinstance(event, yaml.AliasEvent):
            self._aliases += 1
            if self._aliases > MAX_ALIASES:
                raise _Refused(f"more than {MAX_ALIASES} alias uses (*name): expected a "
                               "parameter file, not an alias expansion", event.start_mark)
            node = super().compose_node(parent, index)
            if id(node) not in self._sizes:
                raise _Refused(f"alias *{shortened(event.anchor)} is used inside its own "
                               "anchor (a recursive structure)", event.start_mark)
            return node
        self._depth += 1
        if self._depth > MAX_DEPTH:
            raise _Refused(f"nesting deeper than {MAX_DEPTH} levels: expected a parameter "
                           "file", event.start_mark)
        try:
            node = super().compose_node(parent, index)
        finally:
            self._depth -= 1
        if isinstance(node, yaml.MappingNode):
            children = [n for pair in node.value for n in pair]
        elif isinstance(node, yaml.SequenceNode):
            children = node.value
        else:
            children = []
        size = 1 + sum(self._sizes[id(child)] for child in children)
        if size > MAX_NODES:
            raise _Refused(f"expands to more than {MAX_NODES} values (aliases expanded): "
                           "expected a parameter file", node.start_mark)
        self._sizes[id(node)] = size
        return node

    def get_single_node(self) -> Any:
        node = super().get_single_node()
        if node is not None:
            self._check_keys(node, (), set())
        return node

    def _check_keys(self, node: Any, path: tuple[str, ...], seen: set[int]) -> None:
        """Refuse a key given twice in one mapping (YAML keeps the last one silently)."""
        if id(node) in seen:  # an aliased node: checked where it was defined
            return
        seen.add(id(node))
        if isinstance(node, yaml.SequenceNode):
            for i, child in enumerate(node.value):
                self._check_keys(child, (*path, str(i)), seen)
        elif isinstance(node, yaml.MappingNode):
            lines: dict[Any, int] = {}
            for key_node, value_node in node.value:
                here = path
                if isinstance(key_node, yaml.ScalarNode) and key_node.tag != MERGE_TAG:
                    key = self.construct_object(key_node, deep=True)
                    line = key_node.start_mark.line + 1
                    here = (*path, shortened(str(key)))
                    first = lines.get(key)
                    if first is not None:
                        twice = f"on line {line}" if first == line else \
                            f"(lines {first} and {line})"
                        raise _Refused(f"{'.'.join(here)} given twice {twice}: expected "
                                       "each key once")
                    lines[key] = line
                self._check_keys(value_node, here, seen)


MERGE_TAG = "tag:yaml.org,2002:merge"

_FloatSafeLoader.add_implicit_resolver(
    "tag:yaml.org,2002:float",
    re.compile(
        r"""^(?:[-+]?(?:[0-9][0-9_]*)\.[0-9_]*(?:[eE][-+]?[0-9]+)?
        |[-+]?(?:[0-9][0-9_]*)(?:[eE][-+]?[0-9]+)
        |\.[0-9_]+(?:[eE][-+]?[0-9]+)?
        |[-+]?\.(?:inf|Inf|INF)
        |\.(?:nan|NaN|NAN))$""",
        re.X,
    ),
    list("-+0123456789."),
)


def shortened(text: str, limit: int = MAX_SHOWN) -> str:
    """``text`` as an error line shows it: control characters escaped (a ``\\r`` or
    ``\\n`` in a key must not break the line), cut to ``limit`` characters."""
    text = one_line(text[: 4 * limit])
    return text if len(text) <= limit else text[: limit - 3] + "..."


def one_line(text: str) -> str:
    """``text`` with every non-printable character (newlines, ``\\r``, NUL, ...) escaped
    as in a Python literal: an error message is one line whatever the input held."""
    if text.isprintable():
        return text
    return "".join(c if c.isprintable() else repr(c)[1:-1] for c in text)


def format_value(value: Any, limit: int = MAX_SHOWN) -> str:
    """A value as an error line shows it: its repr, bounded in size and time.

    ``reprlib`` stops at a few levels and items, so a huge (or alias-shared) structure
    costs no more than a small one; the result is cut to ``limit`` characters.
    """
    return shortened(_REPR.repr(value), limit)


_REPR = reprlib.Repr()
_REPR.maxlevel, _REPR.maxlist, _REPR.maxdict, _REPR.maxtuple = 3, 6, 6, 6
_REPR.maxstring = _REPR.maxother = _REPR.maxlong = MAX_SHOWN


def load_yaml(text: str, source: str, expected: str = "expected valid YAML") -> Any:
    """Parse YAML text with :class:`_FloatSafeLoader`; any failure is a one-line ConfigError
    ``<source>: line L, column C: <problem> (<expected>)``."""
    single_line = "\n" not in text
    loader = None
    try:
        loader = _FloatSafeLoader(text)  # its reader already refuses control characters
        return loader.get_single_data()
    except (_Refused, yaml.YAMLError) as exc:
        mark = getattr(exc, "mark", None) if isinstance(exc, _Refused) else getattr(
            exc, "problem_mark", None)
        where = ""
        if mark is not None:
            where = (f" column {mark.column + 1}:" if single_line
                     else f" line {mark.line + 1}, column {mark.column + 1}:")
        problem = (getattr(exc, "problem", None) or str(exc).split("\n")[0]
                   or "invalid YAML")
        suffix = "" if isinstance(exc, _Refused) else f" ({expected})"
        raise ConfigError(f"{source}:{where} {shortened(problem, 160)}{suffix}") from None
    except (ValueError, TypeError, OverflowError) as exc:  # an explicit tag's constructor
        raise ConfigError(f"{source}: {shortened(str(exc), 160)} ({expected})") from None
    finally:
        if loader is not None:
            loader.dispose()
