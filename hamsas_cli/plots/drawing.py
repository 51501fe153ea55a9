"""Two things matplotlib repeats on every figure it draws, done once (the same pixels).

Drawing a figure is mostly its layout: the constrained layout measures every axis's ticks
and their labels twice, and the draw does it once more. cProfile of the 22 figures of
tests/test_figure_layout.py (their layout and draw, no pixels) found two repetitions
whose results never reach the picture:

- matplotlib's cache of parsed math text is keyed by its parser, one per renderer (one per
  figure and resolution), so the same tick label (``$\\mathdefault{10^{-2}}$``) or DOF
  label (``roll $\\theta_x$``) is parsed again, by pyparsing, for every figure: 184
  parses of 39 distinct texts.
  :func:`share_math_text` keeps one cache for every renderer of an output kind, keyed as
  matplotlib keys its own (text, dpi, font, antialiasing, hinting): a parse depends on
  nothing else of its renderer;
- a log axis's locator returns its ticks from one decade below the view to two above it
  (``LogLocator.tick_values``), and the axis makes, places and labels a ``Tick`` (five
  artists) for each of them before it keeps the ones in view: a third of the ticks of a
  five-decade frequency axis. :func:`ticks_in_view` returns the ticks in view alone (and
  any within 1e-6 of its ends, relative, far beyond the axis's own 1e-10 tolerance), so
  every tick drawn, its label and its grid line are the same.

Both are installed by :func:`hamsas_cli.plots.style.figure_class` as it imports
matplotlib, and only if matplotlib still has the function each replaces (else it draws
as it is). They hold for the whole process, so for other code drawing in it after that:
a math text is not parsed again when ``mathtext.*`` rcParams change (hamsas sets none),
and a log axis's ``get_xticks()`` gives the ticks in view alone, so that a formatter
reading its ``pos`` counts from the first tick in view (hamsas's ignore ``pos``).
"""

from __future__ import annotations

import functools
from typing import Any

VIEW_SLACK = 1e-6
"""Relative slack at each end of a log axis's view within which a tick is kept."""

MATH_TEXT_CACHE = 512
"""Parsed math texts kept (matplotlib keeps 50, of every parser)."""


def share_math_text(mathtext: Any) -> None:
    """One cache of parsed math text for every ``MathTextParser`` of an output kind
    (``mathtext`` is :mod:`matplotlib.mathtext`)."""
    parser_class = mathtext.MathTextParser
    parse = getattr(parser_class._parse_cached, "__wrapped__", None)
    if parse is None or getattr(parser_class, "_shared_by_hamsas", False):
        return
    first: dict[str, Any] = {}

    @functools.lru_cache(MATH_TEXT_CACHE)
    def parsed(kind, s, dpi, prop, antialiased, load_glyph_flags):
        return parse(first[kind], s, dpi, prop, antialiased, load_glyph_flags)

    def shared(self, s, dpi, prop, antialiased, load_glyph_flags):
        kind = self._output_type
        first.setdefault(kind, self)
        return parsed(kind, s, dpi, prop, antialiased, load_glyph_flags)

    parser_class._parse_cached = shared
    parser_class._shared_by_hamsas = True


def ticks_in_view(ticker: Any) -> None:
    """``LogLocator`` (``ticker`` is :mod:`matplotlib.ticker`) locating an axis's ticks
    returns those in its view (within :data:`VIEW_SLACK`) alone."""
    locator = ticker.LogLocator
    if "__call__" not in vars(locator) or getattr(locator, "_in_view_by_hamsas", False):
        return
    located = locator.__call__

    def in_view(self):
        locs = located(self)
        lo, hi = sorted(self.axis.get_view_interval())
        return locs[(locs >= lo * (1 - VIEW_SLACK)) & (locs <= hi * (1 + VIEW_SLACK))]

    locator.__call__ = in_view
    locator._in_view_by_hamsas = True
