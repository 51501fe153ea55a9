"""LIGO DTT (diaggui) measurements in: XML through dttxml, and DTT's text export.

DTT XML is read through dttxml's ``DiagAccess.xfer(B, A)``: a swept-sine transfer function
as stored, or an FFT one from the CSD and the ASD of A (:func:`read_dtt_xml`); DTT's text
export of a transfer function is ``f Re Im`` rows (:func:`parse_dtt_text`). XML is parsed
from the bytes read, by expat, which fetches no external entity and caps entity expansion.
"""

from __future__ import annotations

import io
import math
import re
import warnings
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from hamsas_cli.errors import DataError
from hamsas_cli.fit.measurement import MAX_POINTS, Measurement, validate_measurement
from hamsas_cli.io.data_file import (
    one_line,
    printable,
    read_file_bytes,
    refuse_too_many,
    resolve_dof,
    stated_dof,
)

_EMPTY_STREAM = re.compile(rb"<Stream\b[^>]*?(?:/>|>\s*</Stream>)")
"""A ``<Stream>`` element without data (self-closing or blank)."""


def _dtt_access(path: Path):
    with warnings.catch_warnings():
        # declarative (a dttxml dependency) warns about dropped Python 2 support on import.
        warnings.simplefilter("ignore", DeprecationWarning)
        try:
            import dttxml
        except ImportError:  # pragma: no cover - dttxml is a dependency
            raise DataError(f"{path}: reading DTT XML needs the 'dttxml' package "
                            "(pip install dttxml)") from None
        data = read_file_bytes(path, "a DTT XML export")
        empty = _EMPTY_STREAM.search(data)
        if empty:  # dttxml would decode None: "argument should be a bytes-like object"
            line = data.count(b"\n", 0, empty.start()) + 1
            raise DataError(f"{path}: line {line}: an empty <Stream> element: expected "
                            "base64-encoded data")
        try:  # from the bytes read: no second open, no entity or DTD fetched (ElementTree)
            return dttxml.DiagAccess(io.BytesIO(data))
        except Exception as exc:  # a foreign parser at the data boundary: any failure is bad data
            raise DataError(f"{path}: cannot parse as DTT (diaggui) XML "
                            f"({type(exc).__name__}: {one_line(exc)}); expected a diaggui "
                            ".xml file") from None


@dataclass(frozen=True)
class DttEntry:
    """One measured result of a DTT file (reference traces are not listed).

    ``kind`` is ``"TF"`` (a stored transfer function B/A, swept sine), ``"CSD"`` (a
    cross-spectrum between A and B, FFT) or ``"ASD"`` (channel A alone, ``b`` is None).
    """

    kind: str
    a: str
    b: str | None
    averages: int | None
    coherence: bool


def _measured_results(access, kind: str) -> dict:
    """The results of one kind keyed by channel A, without DTT's reference traces."""
    return {str(a): r for a, r in access.results.get(kind, {}).items() if "(REF" not in str(a)}


def _averages(result) -> int | None:
    n = getattr(result, "averages", None)
    return int(n) if n else None


def dtt_contents(access) -> list[DttEntry]:
    """Every transfer function, cross-spectrum pair (each pair once) and ASD of a DTT file,
    in file order."""
    coh = _measured_results(access, "COH")

    def has_coherence(a: str, b: str) -> bool:
        return ((a in coh and b in coh[a].channelB_inv)
                or (b in coh and a in coh[b].channelB_inv))

    out = []
    for a, tf in _measured_results(access, "TF").items():
        out += [DttEntry("TF", a, str(b), _averages(tf), has_coherence(a, str(b)))
                for b in tf.channelB if str(b) != a]
    seen: set[frozenset[str]] = set()
    for a, csd in _measured_results(access, "CSD").items():
        for b in map(str, csd.channelB):
            if b != a and frozenset((a, b)) not in seen:
                seen.add(frozenset((a, b)))
                out.append(DttEntry("CSD", a, b, _averages(csd), has_coherence(a, b)))
    out += [DttEntry("ASD", a, None, _averages(psd), False)
            for a, psd in _measured_results(access, "PSD").items()]
    return out


_SHOWN = 8
"""Transfer functions named at most in a message (``--list-channels`` lists them all)."""


def dtt_transfer_functions(access) -> list[tuple[str, str, str]]:
    """The (input A, output B, kind) of every transfer function B/A a DTT file gives.

    ``kind`` ``"TF"``: a stored swept-sine result, as stored. ``"CSD"``: an FFT
    cross-spectrum, which gives B/A when the file holds the ASD of A (and A/B when it holds
    the ASD of B); dttxml forms B/A = CSD / ASD_A² (see :func:`read_dtt_xml`).
    """
    asd = set(_measured_results(access, "PSD"))
    pairs: list[tuple[str, str, str]] = []
    for e in dtt_contents(access):
        if e.kind == "TF":
            pairs.append((e.a, str(e.b), "TF"))
        elif e.kind == "CSD":
            pairs += [(a, b, "CSD") for a, b in ((e.a, str(e.b)), (str(e.b), e.a)) if a in asd]
    stored = {(a, b) for a, b, kind in pairs if kind == "TF"}  # dttxml prefers a stored TF
    return [p for p in pairs if p[2] == "TF" or (p[0], p[1]) not in stored]


def dtt_channel_listing(path: str | Path) -> str:
    """What a DTT XML file holds, one line per result (``hamsas fit --list-channels``).

    ``TF  B/A``: a stored transfer function; ``CSD  B/A, A/B``: a cross-spectrum, giving
    each ratio whose denominator has an ASD in the file; ``ASD  A``: a spectrum alone (not
    a transfer function). Each line ends with the coherence (there or not) and the averages.
    """
    path = Path(path)
    if path.suffix.lower() != ".xml":
        raise DataError(f"{path}: --list-channels: file type {path.suffix or '(none)'!r}: "
                        "expected a DTT .xml file")
    access = _dtt_access(path)
    asd = set(_measured_results(access, "PSD"))
    lines = []
    for e in dtt_contents(access):
        avg = f"{e.averages} averages" if e.averages else "averages not stated"
        coh = "coherence" if e.coherence else "no coherence"
        if e.kind == "TF":
            lines.append(f"TF   {e.b}/{e.a}  {coh}, {avg}")
        elif e.kind == "CSD":
            ratios = [f"{b}/{a}" for a, b in ((e.a, e.b), (e.b, e.a)) if a in asd]
            gives = ", ".join(ratios) if ratios else f"{e.b}/{e.a} (no ASD to divide by)"
            lines.append(f"CSD  {gives}  {coh}, {avg}")
        else:
            lines.append(f"ASD  {e.a}  {avg}")
    return "\n".join(lines) if lines else f"{path}: no transfer function, CSD or ASD result"


def read_dtt_xml(
    path: str | Path, dof: str, input_channel: str | None = None,
    output_channel: str | None = None,
) -> Measurement:
    """Transfer function ``output / input`` (DTT's B/A), its coherence and averages from a
    DTT XML file, through dttxml's own ``DiagAccess.xfer(B, A)``.

    ``input_channel`` is the ground sensor (DTT's channel A), ``output_channel`` the table
    sensor (B). When the file gives one transfer function only, both may be omitted.

    A swept-sine file stores B/A. An FFT file stores CSDs and ASDs; dttxml forms
    B/A = S_BA / ASD_A², where DTT's CSD row B of the result with channel A is
    S_AB = <A conj(B)> and S_BA = conj(S_AB) (dttxml ``csd(chn1, chn2)``: chn2 conjugated).
    The 0 Hz (DC) bin of an FFT measurement is dropped. A coherence outside [0, 1] is an
    error naming the pair, the frequency and the value (as for CSV).
    """
    try:
        return _read_dtt_xml(Path(path), dof, input_channel, output_channel)
    except DataError as exc:
        message = printable(str(exc))  # channel names come from the file
        if message == str(exc):
            raise
        raise DataError(message) from None


def _read_dtt_xml(path: Path, dof: str, input_channel: str | None,
                  output_channel: str | None) -> Measurement:
    access = _dtt_access(path)
    pairs = dtt_transfer_functions(access)
    contents = dtt_contents(access)
    asds = [e.a for e in contents if e.kind == "ASD"]
    if not pairs:
        if asds and not any(e.kind in ("TF", "CSD") for e in contents):
            raise DataError(f"{path}: ASDs only ({', '.join(asds)}): an ASD is not a "
                            "transfer function; expected a DTT swept-sine transfer function "
                            "or an FFT measurement with CSDs (B/A = CSD/ASD_A^2)")
        raise DataError(f"{path}: no transfer-function result: expected a DTT swept-sine or "
                        "FFT measurement with a transfer function or CSDs and ASDs")
    chosen = [(a, b, kind) for a, b, kind in pairs
              if (input_channel is None or a == input_channel)
              and (output_channel is None or b == output_channel)]
    listing = "; ".join(f"{b}/{a}" for a, b, _ in pairs[:_SHOWN])
    if len(pairs) > _SHOWN:
        listing += f"; ... ({len(pairs)} in all: hamsas fit --list-channels {path})"
    if not chosen:
        if input_channel in asds and output_channel in asds:
            raise DataError(f"{path}: channels {output_channel}/{input_channel}: only their "
                            "ASDs are in the file (no CSD or transfer function between them); "
                            f"expected one of {listing} (--output-channel/--input-channel)")
        raise DataError(f"{path}: channels {output_channel}/{input_channel}: not in the file; "
                        f"expected one of {listing} (--output-channel/--input-channel)")
    if len(chosen) > 1:
        raise DataError(f"{path}: {len(chosen)} transfer functions: expected one; choose with "
                        f"--input-channel/--output-channel among {listing}")
    a, b, kind = chosen[0]
    source = f"{path} [{b}/{a}]"
    try:
        xfer = access.xfer(b, a)
        values = np.asarray(xfer.xfer, dtype=complex).reshape(-1)
        f = np.asarray(xfer.FHz, dtype=float).reshape(-1)
        averages = _averages(xfer)
        try:
            coherence = np.asarray(xfer.coh, dtype=float).reshape(-1)
        except KeyError:  # no coherence result for this pair
            coherence = None
    except (KeyError, IndexError, RuntimeError, ValueError) as exc:  # dttxml at the boundary
        raise DataError(f"{source}: dttxml cannot form the transfer function "
                        f"({type(exc).__name__}: {exc}); expected matching CSD/ASD or TF "
                        "results") from None
    if kind == "CSD" and len(f) and f[0] == 0:  # the DC bin of an FFT measurement
        f, values = f[1:], values[1:]
        coherence = coherence[1:] if coherence is not None else None
    return validate_measurement(f, values, coherence, dof, source, averages=averages,
                                locations=[f"{v:.6g} Hz" for v in f])



def _numbers(line: str) -> list[float] | None:
    try:
        return [float(cell) for cell in line.split()]
    except ValueError:
        return None


def is_dtt_text(text: str) -> bool:
    """Whether text is a DTT text export: its first line that is not blank nor a ``#``
    comment is numbers separated by blanks (a hamsas CSV starts with a header instead)."""
    for raw in text.removeprefix("\ufeff").splitlines():
        line = raw.strip()
        if line and not line.startswith("#"):
            return _numbers(line) is not None
    return False


def parse_dtt_text(text: str, dof: str | None, source: str = "<txt>") -> Measurement:
    """DTT's text export of one transfer function: rows ``f [Hz]  Re  Im`` separated by
    blanks, no header (``#`` lines and blank lines are skipped). A leading 0 Hz row (the DC
    bin of an FFT export) is dropped. DTT's export of a spectrum (``f  ASD``) is refused.
    ``dof`` None: the DOF a ``# dof: <d>`` comment states (:func:`resolve_dof`)."""
    rows: list[list[float]] = []
    lines: list[str] = []
    text_lines = text.removeprefix("\ufeff").splitlines()
    for number, raw in enumerate(text_lines, start=1):
        line = raw.strip()
        if not line or line.startswith("#"):
            continue
        if len(rows) == MAX_POINTS:
            refuse_too_many(source, number, text_lines, len(rows))
        row = _numbers(line)
        if row is None:
            raise DataError(f"{source}: line {number}: {line[:40]!r}: expected numbers "
                            "f [Hz], Re, Im separated by blanks (DTT text export)")
        if len(row) == 2 and not rows:
            raise DataError(f"{source}: line {number}: 2 columns: a DTT spectrum (f, ASD) "
                            "export is not a transfer function; expected 3 columns f [Hz], "
                            "Re, Im (DTT's transfer-function text export)")
        if len(row) != 3:
            raise DataError(f"{source}: line {number}: {len(row)} columns: expected 3, "
                            "f [Hz], Re, Im (DTT's text export of one transfer function)")
        for name, value in zip(("f", "Re", "Im"), row, strict=True):
            if not math.isfinite(value):
                raise DataError(f"{source}: line {number}: {name}: {value}: expected a "
                                "finite number")
        rows.append(row)
        lines.append(f"line {number}")
    if not rows:
        raise DataError(f"{source}: no data rows: expected lines f [Hz], Re, Im")
    if rows[0][0] == 0:  # the DC bin of an FFT export
        rows, lines = rows[1:], lines[1:]
    table = np.array(rows).reshape(-1, 3)
    dof = resolve_dof(dof, stated_dof(text_lines, source), source)
    return validate_measurement(table[:, 0], table[:, 1] + 1j * table[:, 2], None, dof,
                                source, locations=lines)

