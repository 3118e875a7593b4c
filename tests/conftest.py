"""Fixtures every test folder may use: a synthetic subject file."""

from __future__ import annotations

from pathlib import Path

import pytest

from hzd_cli.io.subject_csv import write_subject_csv
from tests.support.synthetic import synthetic_subject


@pytest.fixture
def synthetic_csv(tmp_path: Path) -> Path:
    path = tmp_path / "synthetic.csv"
    write_subject_csv(path, synthetic_subject(noise=0.002))
    return path
