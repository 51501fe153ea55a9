"""Floor 6: files -- atomic writes, one module per file schema, the measured-data readers.

The only room that writes files (figures are drawn by :mod:`hamsas_cli.plots` and written
by :mod:`hamsas_cli.io.figures`).
"""
