"""The package version (one place; written into every output file)."""

__version__ = "0.1.0"
