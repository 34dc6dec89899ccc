"""Shared fixtures and paths of the pytest suite (mirrors the Rust tests of the core and the
simulator)."""

from __future__ import annotations

import os
import tempfile
from pathlib import Path

import pytest
from hypothesis.configuration import set_hypothesis_home_dir

os.environ.setdefault("MPLBACKEND", "Agg")
# Hypothesis keeps no example database here (the soundness tests are derandomized); its
# folder goes to a temporary directory, not into the work tree.
set_hypothesis_home_dir(os.path.join(tempfile.gettempdir(), "intervade-hypothesis"))

#: The repository root (python/tests/ -> ..).
ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="session")
def root() -> Path:
    """The repository root."""
    return ROOT
