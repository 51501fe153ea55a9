"""A measured data file read within limits, and the DOF it states: what every reader of
measured data shares (:mod:`hamsas_cli.io.measured` CSV and dispatch, :mod:`hamsas_cli.io.dtt`,
:mod:`hamsas_cli.io.measured_h5`).

A text file may state the DOF it measured in a comment line ``# dof: x`` (or the first
line ``hamsas synth`` writes, ``# hamsas synth: x transmissibility, ...``,
:func:`stated_dof`): it is used when no DOF is given, and a DOF given that contradicts it
is refused (:func:`resolve_dof`). A comment ``# input: ry`` says which ground DOF was
driven, off the diagonal (:func:`stated_input`; ``hamsas synth --input`` writes it).
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from pathlib import Path

from hamsas_cli import dofs
from hamsas_cli.errors import DataError
from hamsas_cli.fit.measurement import too_many_points
from hamsas_cli.tables import MAX_FILE_BYTES, read_bytes, read_text


def one_line(text: object) -> str:
    """A foreign message (a parser's exception) on one line, at most 200 characters."""
    flat = " ".join(str(text).split())
    return flat if len(flat) <= 200 else flat[:197] + "..."


def printable(message: str) -> str:
    """``message`` with every line break or control character escaped (a channel name
    read from a file may hold one): a DataError stays one line whatever the file says."""
    if message.isprintable():
        return message
    return "".join(c if c.isprintable() else repr(c)[1:-1] for c in message)


def read_file_bytes(path: Path, what: str) -> bytes:
    """The bytes of a regular file of at most :data:`MAX_FILE_BYTES`, or one line
    (:func:`hamsas_cli.tables.read_bytes`: a FIFO, a device or a directory is refused
    before a byte is read, and no more than the limit is ever read)."""
    return read_bytes(path, what, DataError, MAX_FILE_BYTES)


def measured_text(path: Path, what: str) -> str:
    """A measured text file's contents (regular, UTF-8, at most :data:`MAX_FILE_BYTES`)."""
    return read_text(path, what, max_bytes=MAX_FILE_BYTES)


def data_lines(lines: Sequence[str]) -> int:
    """How many lines are neither blank nor ``#`` comments."""
    return sum(1 for raw in lines if (line := raw.strip()) and not line.startswith("#"))


def refuse_too_many(source: str, number: int, lines: Sequence[str], before: int) -> None:
    """Stop parsing at line ``number``, the first row past :data:`MAX_POINTS`: count the
    remaining rows (no parsing) for the message."""
    total = before + data_lines(lines[number - 1:])
    raise DataError(f"{source}: line {number}: {total} data rows: {too_many_points()}")



_STATED_DOF = re.compile(r"#\s*(?:dof:\s*(\S+)|(?:hamsas synth:\s*(\S+)|(x|y|z|rx|ry|rz))"
                         r" transmissibility\b.*)")
"""A comment stating the file's DOF: ``# dof: x``, ``hamsas synth``'s first line
(``# hamsas synth: x transmissibility, ...``) or a line starting the same without the
prefix (``# x transmissibility ...``)."""


def stated_dof(lines: Sequence[str], source: str) -> tuple[str, int] | None:
    """The DOF a text file's comments state, and its line number (1-based), or None.

    ``# dof: <d>``, ``# hamsas synth: <d> transmissibility, ...`` or ``# <d>
    transmissibility ...`` (``<d>`` a DOF name), the first one found;
    a stated DOF that is none of :data:`~hamsas_cli.dofs.TABLE_DOFS` is one line.
    """
    for number, raw in enumerate(lines, start=1):
        match = _STATED_DOF.fullmatch(raw.strip())
        if match is None:
            continue
        dof = match.group(1) or match.group(2) or match.group(3)
        if dof not in dofs.TABLE_DOFS:
            raise DataError(f"{source}: line {number}: dof {dof!r} stated: expected one of "
                            f"{', '.join(dofs.TABLE_DOFS)}")
        return dof, number
    return None


_STATED_INPUT = re.compile(r"#\s*input:\s*(\S+)")
"""A comment stating the ground DOF driven: ``# input: ry`` (``hamsas synth --input``)."""


def stated_input(lines: Sequence[str], source: str) -> str | None:
    """The ground DOF a text file's comments say was driven (``# input: <d>``, the first
    one found), or None; one that is none of :data:`~hamsas_cli.dofs.TABLE_DOFS` is one
    line."""
    for number, raw in enumerate(lines, start=1):
        match = _STATED_INPUT.fullmatch(raw.strip())
        if match is None:
            continue
        if match.group(1) not in dofs.TABLE_DOFS:
            raise DataError(f"{source}: line {number}: input {match.group(1)!r} stated: "
                            f"expected one of {', '.join(dofs.TABLE_DOFS)}")
        return match.group(1)
    return None


def resolve_dof(given: str | None, stated: tuple[str, int] | None, source: str) -> str:
    """The DOF of a measurement: the one ``given`` (``--dof``, a set entry's ``dof``) and
    the one the file ``stated`` (:func:`stated_dof`) must agree; one of them is needed.

    Raises
    ------
    DataError
        ``given`` contradicts the file, or neither says a DOF.
    """
    if stated is None and given is None:
        raise DataError(f"{source}: no DOF: the file does not say which DOF it measured; "
                        f"expected --dof (a set entry's dof:), one of "
                        f"{', '.join(dofs.TABLE_DOFS)}, or a '# dof: <d>' comment line in "
                        "the file")
    if stated is None:
        return given
    if given is not None and given != stated[0]:
        raise DataError(f"{source}: line {stated[1]}: the file says dof {stated[0]}, dof "
                        f"{given} was given: expected the DOF the file measured")
    return stated[0]
