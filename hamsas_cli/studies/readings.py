"""What each reading of the T060037 note implies, where its table and text disagree.

The note (LIGO-T060037-00, sec. 2.3 table and the text of secs. 2-3) contradicts
itself in a few places and is silent in others (``docs/physics.md``,
"Where the seed disagrees with itself"). For each such place,
:func:`seed_readings` builds the configuration each reading implies (the
disputed value changed, everything else as configured), runs the model on it
and returns the numbers as :class:`Reading` rows; :func:`format_text` renders them for a
terminal (``hamsas seed-notes``), :func:`format_markdown` as the table of
``docs/seed-notes.md`` (``hamsas seed-notes --format md``).

Nothing here is fitted or tuned: the alternative readings are made by dumping the
validated parameters, changing one value and validating again, so each reading
is a configuration the CLI could run with ``--set``.
"""

from __future__ import annotations

import math
import textwrap
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass

import numpy as np

from hamsas_cli.config.edits import with_values
from hamsas_cli.config.parameters import Parameters
from hamsas_cli.errors import ModelError
from hamsas_cli.model.assembly import Model, assemble, freeze
from hamsas_cli.model.elements import N_FILTERS, N_LEGS, ip_design, wand_design
from hamsas_cli.solve.modes import Mode, modes
from hamsas_cli.solve.transmissibility import transmissibility
from hamsas_cli.units import amplitude_db

#: The note's values that the baseline may not carry (so that the readings do not
#: depend on which ones a configuration chose).
TABLE_IP_FREQUENCY_HZ = 0.05  # sec. 2.3 table
TEXT_IP_FREQUENCY_HZ = 0.03  # sec. 2.2, Figs. 5-7, 11
TEXT_IP_VARIANT_HZ = 0.02  # sec. 5, 6 (the remedy variant)
TEXT_VERTICAL_SATURATION_DB = -60.0  # secs. 3, 5: "about -60 dB"
TEXT_HORIZONTAL_SATURATION_DB = -65.0  # sec. 3: "about -65 dB" above 2 Hz
TEXT_VERTICAL_QUALITY_FACTOR = 3.0  # sec. 3: "about 3"
TEXT_LITTLE_PENDULUM_HZ = 103.0  # Fig. 5 caption and sec. 3
TABLE_IP_SPACING_X_M = 0.1  # sec. 2.3 table, "0.1 m, 1.105 m"
TYPO_IP_SPACING_X_M = 1.1  # the reading of 0.1 m as a typo, matching the GAS 1.1 m

X_CHAIN = ("table.x", "spring_box.x", "ip.x")
"""Free coordinates of the horizontal x chain (ground -> IP -> spring box -> table)."""


@dataclass(frozen=True)
class Reading:
    """What each reading of one disputed (or unstated) value of the note implies.

    Attributes
    ----------
    topic : str
        The disagreement, e.g. ``"IP frequency"``.
    quantity : str
        The computed quantity, e.g. ``"|T_x| at 1 Hz"``.
    unit : str
        Its unit (``"Hz"``, ``"dB"``, ``"kg"``, ``"m"``, ``"dB/decade"``, ``"1"``).
    values : dict of str to float
        The quantity under each reading, keyed by a label naming the reading
        (e.g. ``"table 0.05 Hz"``). Some rows also carry the number the note states,
        under ``"text (secs. 3, 5)"``, ``"text, above 2 Hz"`` or ``"text (Fig. 5)"``,
        beside the computed ones; every other value is computed by the model.
    chosen : str
        Label (a key of ``values``) of the reading the configuration uses; for the IP
        frequency, the labels of all configured variants joined by ``" and "``; a
        short phrase when the row is derived with nothing to choose, or when the
        configuration matches none of the readings.
    note : str
        One sentence on what the row shows.
    """

    topic: str
    quantity: str
    unit: str
    values: dict[str, float]
    chosen: str
    note: str


# --------------------------------------------------------------------------- helpers
def _transmissibility_db(model: Model, dof: str, frequency_hz: Sequence[float]) -> np.ndarray:
    """|T[dof, dof]| [dB] at a few frequencies [Hz]."""
    return amplitude_db(transmissibility(model, np.asarray(frequency_hz, float)).element(dof))


def _chain_modes(model: Model, chain: Iterable[str] = X_CHAIN) -> list[Mode]:
    """Modes whose dominant coordinate lies on ``chain``, lowest first.

    For the x chain these are the IP mode, the coupled GAS mode (table against spring
    box, the note's "1.2 Hz") and the little-pendulum mode (the note's "103 Hz").
    """
    chain = set(chain)
    return [m for m in modes(model) if m.dominant_dof in chain]


def _lowest_mode(model: Model, dof: str) -> Mode:
    """The lowest mode whose dominant coordinate is ``dof``.

    Raises
    ------
    ModelError
        If no mode is dominated by ``dof``.
    """
    found = [m for m in modes(model) if m.dominant_dof == dof]
    if not found:
        raise ModelError(f"no mode of the model is dominated by {dof}; expected at least one "
                         "(is the configuration far from symmetric?)")
    return found[0]


def _first_crossing_hz(frequency_hz: np.ndarray, level_db: np.ndarray, target_db: float
                       ) -> float:
    """First frequency [Hz] where a falling curve reaches ``target_db``, interpolated
    linearly in (log f, dB); NaN if it never does on the grid."""
    below = np.flatnonzero(level_db <= target_db)
    if below.size == 0 or below[0] == 0:
        return math.nan
    i = int(below[0])
    logf = np.log10(frequency_hz[i - 1 : i + 1])
    fraction = (target_db - level_db[i - 1]) / (level_db[i] - level_db[i - 1])
    return float(10 ** (logf[0] + fraction * (logf[1] - logf[0])))


def _chosen(labels: Mapping[str, float], value: float, unit: str) -> str:
    """Label whose parameter value equals the configured ``value``, else a phrase."""
    for label, candidate in labels.items():
        if math.isclose(candidate, value, rel_tol=1e-12):
            return label
    return f"neither (config: {value:g} {unit})"


def _fmt_q(q: float) -> str:
    return "lossless" if math.isinf(q) else f"Q = {q:g}"


# --------------------------------------------------------------------------- topics
def _ip_frequency(params: Parameters) -> list[Reading]:
    """(a) IP frequency: table 0.05 Hz vs text 30 mHz (and the 20 mHz variant)."""
    topic = "IP frequency"
    readings = {
        f"table {TABLE_IP_FREQUENCY_HZ:g} Hz": TABLE_IP_FREQUENCY_HZ,
        f"text {TEXT_IP_FREQUENCY_HZ:g} Hz": TEXT_IP_FREQUENCY_HZ,
        f"text variant {TEXT_IP_VARIANT_HZ:g} Hz": TEXT_IP_VARIANT_HZ,
    }
    configured = [v.frequency_hz for v in params.ip_variants]
    chosen = " and ".join(
        label for label, f in readings.items()
        if any(math.isclose(f, c, rel_tol=1e-12) for c in configured)
    ) or f"none (config: {', '.join(f'{c:g}' for c in configured)} Hz)"
    ip_mode, coupled, tx1, tx2 = {}, {}, {}, {}
    for label, f_ip in readings.items():
        model = assemble(params, f_ip)
        chain = _chain_modes(model)
        ip_mode[label] = float(chain[0].frequency_hz)
        coupled[label] = float(chain[1].frequency_hz)
        tx1[label], tx2[label] = (float(v) for v in _transmissibility_db(model, "x", [1.0, 2.0]))
    shift = max(abs(ip_mode[label] / f - 1) for label, f in readings.items())
    return [
        Reading(topic, "IP x mode (lowest x-chain mode)", "Hz", ip_mode, chosen,
                "The IP is tuned with the payload rigid on the legs; the full model moves it "
                f"by {100 * shift:.2g} % at most."),
        Reading(topic, "coupled horizontal mode (note: 1.2 Hz)", "Hz", coupled, chosen,
                "Table against spring box through the GAS horizontal springs; barely moved "
                "by the IP tuning."),
        Reading(topic, "|T_x| at 1 Hz", "dB", tx1, chosen,
                "A softer IP lowers the response below and around the 1.2 Hz peak "
                "(the note's remedy, sec. 6)."),
        Reading(topic, "|T_x| at 2 Hz", "dB", tx2, chosen,
                "Above the coupled mode the IP tuning matters less."),
    ]


def _vertical_saturation(params: Parameters) -> list[Reading]:
    """(b) Vertical "saturation about -60 dB" vs 0.03 Hz / 20 Hz, viscous vs hysteretic."""
    topic = "vertical saturation"
    q = TEXT_VERTICAL_QUALITY_FACTOR
    f_ip = params.ip_variants[0].frequency_hz
    lossless = with_values(params, {"gas.vertical.damping.quality_factor": math.inf})
    # Far above the notch (|T| = plateau (1 - (fn/f)^2) / (1 - (f0/f)^2), 4e-10 away at 1 MHz)
    plateau_db = float(_transmissibility_db(assemble(lossless, f_ip), "z", [1.0e6])[0])
    kinds = {f"viscous Q = {q:g}": "viscous", f"hysteretic Q = {q:g}": "hysteretic"}
    configured = params.gas.vertical.damping
    chosen_damping = next(
        (label for label, kind in kinds.items()
         if kind == configured.type and math.isclose(configured.quality_factor, q)),
        f"neither (config: {configured.type} {_fmt_q(configured.quality_factor)})",
    )
    at = {10.0: {}, 20.0: {}, 100.0: {}}
    crossing, deepest_db, deepest_hz = {}, {}, {}
    crossing_grid = np.geomspace(0.1, 1.0e3, 4001)  # 1e-3 decade steps
    notch_grid = np.geomspace(1.0, 1.0e4, 4001)
    for label, kind in kinds.items():
        model = assemble(with_values(params, {"gas.vertical.damping.type": kind,
                                              "gas.vertical.damping.quality_factor": q}), f_ip)
        for f, value in zip(at, _transmissibility_db(model, "z", list(at)), strict=True):
            at[f][label] = float(value)
        crossing[label] = _first_crossing_hz(
            crossing_grid, _transmissibility_db(model, "z", crossing_grid),
            TEXT_VERTICAL_SATURATION_DB)
        level = _transmissibility_db(model, "z", notch_grid)
        deepest_db[label] = float(level.min())
        deepest_hz[label] = float(notch_grid[int(np.argmin(level))])
    f0 = params.gas.vertical.frequency_hz
    fn = params.gas.vertical.notch_frequency_hz
    f0_q_hz = f0 * q
    hidden_hz = fn**2 / (f0 * q)
    table_label = (f"table {params.gas.vertical.frequency_hz:g} Hz / "
                   f"{params.gas.vertical.notch_frequency_hz:g} Hz, lossless")
    return [
        Reading(topic, "saturation level", "dB",
                {"text (secs. 3, 5)": TEXT_VERTICAL_SATURATION_DB, table_label: plateau_db},
                table_label,
                "One wand sets notch and plateau together, (f0/fn)^2; the config keeps the "
                "table's f0 and fn, and the text's -60 dB is where the viscous curve "
                "passes (rows below)."),
        Reading(topic, "|T_z| at 10 Hz", "dB", at[10.0], chosen_damping,
                f"Viscous falls as f0/(Q f) above f0 Q = {f0_q_hz:.2g} Hz, hysteretic as "
                "(f0/f)^2."),
        Reading(topic, "|T_z| at 20 Hz (wand notch)", "dB", at[20.0], chosen_damping,
                "Viscous damping fills the notch; hysteretic keeps a shallow one "
                "(about 1/Q below the plateau)."),
        Reading(topic, "|T_z| at 100 Hz", "dB", at[100.0], chosen_damping,
                "Viscous is still falling as 1/f; hysteretic sits on the lossless plateau."),
        Reading(topic, "frequency where |T_z| = -60 dB", "Hz", crossing, chosen_damping,
                "Where each damping reaches the text's -60 dB."),
        Reading(topic, "deepest |T_z| between 1 Hz and 10 kHz", "dB", deepest_db,
                chosen_damping,
                "Hysteretic: the notch, about 10 dB below the plateau; viscous: no minimum "
                "inside the band."),
        Reading(topic, "frequency of the deepest |T_z| (1 Hz to 10 kHz)", "Hz", deepest_hz,
                chosen_damping,
                "Viscous has its minimum at the grid's top end: it falls monotonically, and "
                f"meets the plateau only near fn^2/(f0 Q) = {hidden_hz:.0f} Hz."),
    ]


def _ip_spacing(params: Parameters) -> list[Reading]:
    """(c) IP legs 0.1 m apart along x (table) vs 1.1 m (typo reading)."""
    topic = "IP leg x-spacing"
    f_ip = params.ip_variants[0].frequency_hz
    spacings = {f"table {TABLE_IP_SPACING_X_M:g} m": TABLE_IP_SPACING_X_M,
                f"typo for {TYPO_IP_SPACING_X_M:g} m": TYPO_IP_SPACING_X_M}
    chosen = _chosen(spacings, params.ip.spacing_x_m, "m")
    yaw, trz = {}, {}
    for label, spacing in spacings.items():
        model = assemble(with_values(params, {"ip.spacing_x_m": spacing}), f_ip)
        yaw[label] = float(_lowest_mode(model, "table.rz").frequency_hz)
        trz[label] = float(_transmissibility_db(model, "rz", [1.0])[0])
    low, high = trz.values()
    delta_db = high - low
    return [
        Reading(topic, f"IP yaw mode (f_ip = {f_ip:g} Hz)", "Hz", yaw, chosen,
                "The legs' yaw stiffness grows with the square of their distance from the "
                "axis; only the yaw-chain modes move."),
        Reading(topic, f"|T_rz| at 1 Hz (f_ip = {f_ip:g} Hz)", "dB", trz, chosen,
                f"{delta_db:+.2g} dB with the {TYPO_IP_SPACING_X_M:g} m pattern."),
    ]


def _ip_centre_of_mass(params: Parameters) -> list[Reading]:
    """(d) The leg's centre of mass 0.534 m: from the top (d = 0.151 m) or the bottom."""
    topic = "IP leg centre of mass"
    f_ip = params.ip_variants[0].frequency_hz
    length = params.ip.length_m
    com = params.ip.centre_of_mass_m
    refs = {f"from top (d = {length - com:.3g} m)": "top",
            f"from bottom (d = {com:.3g} m)": "bottom"}
    chosen = next(label for label, ref in refs.items()
                  if ref == params.ip.centre_of_mass_measured_from)
    lp = {"text (Fig. 5)": TEXT_LITTLE_PENDULUM_HZ}
    saturation, payload = {}, {}
    for label, ref in refs.items():
        p = with_values(params, {"ip.centre_of_mass_measured_from": ref})
        lp[label] = float(_chain_modes(assemble(p, f_ip))[-1].frequency_hz)
        design = ip_design(p, f_ip)
        payload[ref] = design.rigid_payload_mass_kg
        saturation[label] = float(
            amplitude_db(np.array(design.percussion_mass_kg / design.rigid_payload_mass_kg)))
    a_top, a_bottom = payload["top"], payload["bottom"]
    return [
        Reading(topic, "little-pendulum mode (highest x-chain mode)", "Hz", lp, chosen,
                "The leg-top effective mass m delta^2 + I/L^2 on the wire stiffness W/l; "
                "from the top lands near the note's 103 Hz."),
        Reading(topic, "IP saturation -B/A (payload rigid on the legs)", "dB", saturation,
                chosen,
                "B = m delta (1 - delta) - I/L^2 is symmetric under d <-> L - d; only A moves "
                f"(by {abs(a_top - a_bottom):.2g} kg of {a_top:.0f} kg)."),
    ]


def _horizontal_saturation(params: Parameters) -> list[Reading]:
    """(e) Horizontal "about -65 dB above 2 Hz" vs the two-stage chain and the IP alone."""
    topic = "horizontal saturation"
    f_ip = params.ip_variants[0].frequency_hz
    text = "text, above 2 Hz"
    model_label = f"two-stage model (f_ip = {f_ip:g} Hz)"
    model = assemble(params, f_ip)
    frequencies = [2.0, 5.0, 10.0]
    chain = _transmissibility_db(model, "x", frequencies)
    ip_alone_db = float(_transmissibility_db(freeze(model, keep=["ip.x"]), "x", [10.0])[0])
    design = ip_design(params, f_ip)
    b_table = design.percussion_mass_kg / N_LEGS
    b_needed = (design.rigid_payload_mass_kg * 10 ** (TEXT_HORIZONTAL_SATURATION_DB / 20)
                / N_LEGS)
    rows = [
        Reading(topic, f"|T_x| at {f:g} Hz", "dB",
                {text: TEXT_HORIZONTAL_SATURATION_DB, model_label: float(v)}, model_label,
                note)
        for f, v, note in zip(frequencies, chain, (
            "The chain is still falling here: the IP plateau is filtered by the GAS "
            "horizontal stage above its 1.2 Hz mode.",
            "No saturation: the two stages multiply.",
            f"{TEXT_HORIZONTAL_SATURATION_DB - chain[-1]:.2g} dB below the text's level.",
        ), strict=True)
    ]
    ip_label = "IP alone (all but ip.x frozen)"
    rows += [
        Reading(topic, "|T_x| at 10 Hz, IP alone", "dB",
                {text: TEXT_HORIZONTAL_SATURATION_DB, ip_label: ip_alone_db}, ip_label,
                "The report's freeze-all-but-the-IP check: the IP saturation -B/A, "
                f"{ip_alone_db - TEXT_HORIZONTAL_SATURATION_DB:.2g} dB above the text's "
                "level."),
        Reading(topic, "percussion mass B per leg", "kg",
                {"table (m, d, I, L)": float(b_table),
                 f"needed for {TEXT_HORIZONTAL_SATURATION_DB:g} dB IP saturation":
                     float(b_needed)},
                "table (m, d, I, L)",
                "Needed: B = A 10^(-65/20) / 4, with A the payload rigid on the legs; a "
                "counterweight below the flexure (delta < 0) brings B down."),
    ]
    return rows


def _vertical_slope(params: Parameters) -> list[Reading]:
    """(f) Slope of |T_z| from 1 to 10 Hz for viscous vs hysteretic Q = 3."""
    topic = "vertical damping type"
    q = TEXT_VERTICAL_QUALITY_FACTOR
    f_ip = params.ip_variants[0].frequency_hz
    kinds = {f"viscous Q = {q:g}": "viscous", f"hysteretic Q = {q:g}": "hysteretic"}
    configured = params.gas.vertical.damping
    chosen = next(
        (label for label, kind in kinds.items()
         if kind == configured.type and math.isclose(configured.quality_factor, q)),
        f"neither (config: {configured.type} {_fmt_q(configured.quality_factor)})",
    )
    slope = {}
    for label, kind in kinds.items():
        model = assemble(with_values(params, {"gas.vertical.damping.type": kind,
                                              "gas.vertical.damping.quality_factor": q}), f_ip)
        low, high = _transmissibility_db(model, "z", [1.0, 10.0])
        slope[label] = float(high - low)  # one decade
    return [
        Reading(topic, "slope of |T_z| from 1 to 10 Hz", "dB/decade", slope, chosen,
                "Asymptotes -20 (viscous) and -40 (hysteretic), reached only far above "
                f"f0 Q = {params.gas.vertical.frequency_hz * q:.2g} Hz."),
    ]


def _ip_damping(params: Parameters) -> list[Reading]:
    """(g) IP damping: hysteretic (baseline, not in the note) vs viscous (the note's)."""
    topic = "IP damping type"
    f_ip = params.ip_variants[0].frequency_hz
    q = params.ip.damping.quality_factor
    kinds = {f"hysteretic {_fmt_q(q)}": "hysteretic", f"viscous {_fmt_q(q)}": "viscous"}
    chosen = next(label for label, kind in kinds.items() if kind == params.ip.damping.type)
    t2, t10, alone, lp_q = {}, {}, {}, {}
    for label, kind in kinds.items():
        model = assemble(with_values(params, {"ip.damping.type": kind}), f_ip)
        t2[label], t10[label] = (float(v) for v in _transmissibility_db(model, "x", [2.0, 10.0]))
        alone[label] = float(_transmissibility_db(freeze(model, keep=["ip.x"]), "x", [10.0])[0])
        lp_q[label] = float(_chain_modes(model)[-1].quality_factor)
    return [
        Reading(topic, f"|T_x| at 2 Hz (f_ip = {f_ip:g} Hz)", "dB", t2, chosen,
                "A viscous dashpot to the ground leaks a 1/f term through the IP plateau."),
        Reading(topic, f"|T_x| at 10 Hz (f_ip = {f_ip:g} Hz)", "dB", t10, chosen,
                "The GAS stage hides most of the difference by 10 Hz."),
        Reading(topic, "|T_x| at 10 Hz, IP alone", "dB", alone, chosen,
                "Viscous: the plateau -B/A is not reached yet at 10 Hz."),
        Reading(topic, "little-pendulum mode Q", "1", lp_q, chosen,
                "Fig. 5 leaves the 103 Hz mode undamped; a viscous IP dashpot would damp "
                "it heavily."),
    ]


def _wand_geometry(params: Parameters) -> list[Reading]:
    """(h) The wand payload arm the table implies (the note gives only b, m_c, f0, fn)."""
    topic = "wand geometry"
    payload = params.optical_table.mass_kg / N_FILTERS
    designs = {
        "vertical": wand_design(params.gas.vertical, payload),
        "horizontal": wand_design(params.gas.horizontal, payload),
    }
    chosen = "derived (no choice)"
    return [
        Reading(topic, "arm ratio r = b/a", "1",
                {k: float(d.arm_ratio) for k, d in designs.items()}, chosen,
                "From f0, fn, the counterweight 0.1 kg and the payload M/4 per filter."),
        Reading(topic, "payload arm a = b/r", "m",
                {k: float(d.payload_arm_m) for k, d in designs.items()}, chosen,
                f"The vertical a = {designs['vertical'].payload_arm_m:.3g} m is not physical "
                "(a lever far longer than the filter): the table's vertical b, m_c, f0, fn are "
                "not a real wand, only a model device for the plateau (f0/fn)^2."),
    ]


# --------------------------------------------------------------------------- public API
def seed_readings(params: Parameters) -> list[Reading]:
    """Compute what each reading of the note's disputed values implies.

    The topics are (a) the IP frequency, (b) the vertical saturation, (c) the IP leg
    x-spacing, (d) the reference of the leg's centre of mass, (e) the horizontal
    saturation, (f) viscous vs hysteretic vertical damping, (g) the IP damping type and
    (h) the wand geometry; ``docs/seed-notes.md`` discusses each row.

    Parameters
    ----------
    params : Parameters
        The configuration supplying every value that is not in dispute; the IP
        frequency for topics (b)-(h) is its first variant.

    Returns
    -------
    list of Reading
        One row per computed quantity, grouped by topic in the order above.
    """
    return [
        *_ip_frequency(params),
        *_vertical_saturation(params),
        *_ip_spacing(params),
        *_ip_centre_of_mass(params),
        *_horizontal_saturation(params),
        *_vertical_slope(params),
        *_ip_damping(params),
        *_wand_geometry(params),
    ]


def format_text(readings: Sequence[Reading], width: int = 88) -> str:
    """Render readings as wrapped text for a terminal (:func:`format_markdown`'s content).

    One block per topic; under it each quantity with its unit, each reading's value (the
    chosen one marked ``<- chosen``) and the note, wrapped at ``width`` characters.

    Returns
    -------
    str
        Newline-terminated lines, no trailing newline.
    """
    lines: list[str] = []
    topic = None
    for r in readings:
        if r.topic != topic:
            lines += ([""] if lines else []) + [r.topic.upper()]
            topic = r.topic
        lines.append(f"  {r.quantity} [{r.unit}]")
        chosen = {c.strip() for c in r.chosen.split(" and ")}
        for label, v in r.values.items():
            mark = "   <- chosen" if label in chosen else ""
            lines.append(f"    {label}: {format_value(v)}{mark}")
        if not chosen & set(r.values):
            lines.append(f"    chosen: {r.chosen}")
        lines += textwrap.wrap(r.note, width, initial_indent="    ",
                               subsequent_indent="    ", break_on_hyphens=False)
    return "\n".join(lines)


def format_value(value: float) -> str:
    """A number for the table: 4 significant digits (``inf`` for a lossless Q)."""
    if math.isinf(value):
        return "inf" if value > 0 else "-inf"
    return f"{value:.4g}"


def _cell(text: str) -> str:
    """Escape a markdown table cell (``|T_x|`` would otherwise split the cell)."""
    return text.replace("|", "\\|")


def format_markdown(readings: Sequence[Reading]) -> str:
    """Render readings as a markdown table.

    Columns: topic | quantity [unit] | each reading: value | chosen | note.

    Parameters
    ----------
    readings : sequence of Reading

    Returns
    -------
    str
        The table, one row per reading, newline-terminated lines, no trailing newline.
    """
    lines = [
        "| topic | quantity | readings | chosen | note |",
        "|---|---|---|---|---|",
    ]
    for r in readings:
        values = "; ".join(f"{label}: {format_value(v)}" for label, v in r.values.items())
        quantity = f"{r.quantity} [{r.unit}]"
        cells = (r.topic, quantity, values, r.chosen, r.note)
        lines.append("| " + " | ".join(_cell(c) for c in cells) + " |")
    return "\n".join(lines)
