"""Shared fixtures: the baseline parameters and helpers to make variants of them."""

from __future__ import annotations

import os
from typing import Any

import pytest

from hamsas_cli.cli.app import NO_PROGRESS_ENV
from hamsas_cli.config.parameters import Parameters, apply_overrides, load_config, validate


def pytest_configure(config: pytest.Config) -> None:
    """Progress lines off (in subprocesses too): an output check must not depend on how
    fast the machine is; a test of the progress lines unsets it."""
    os.environ[NO_PROGRESS_ENV] = "1"


@pytest.fixture(scope="session")
def baseline() -> Parameters:
    return load_config()


def variant(params: Parameters, *overrides: str) -> Parameters:
    """The parameters with dotted ``key=value`` overrides applied (validated)."""
    data: dict[str, Any] = params.model_dump(mode="python")
    return validate(apply_overrides(data, overrides, "test"), "test")


LOSSLESS = (
    "gas.vertical.damping.quality_factor=.inf",
    "gas.horizontal.damping.quality_factor=.inf",
    "ip.damping.quality_factor=.inf",
    "little_pendulum.damping.quality_factor=.inf",
)
