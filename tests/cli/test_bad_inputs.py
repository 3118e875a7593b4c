"""The fuzz suite of issue 20: every command given bad input fails at once, with one clear message and
no traceback, and leaves every file as it was (no file created, changed or removed).

The cases are the table of tests/support/bad_inputs.py; most run in-process through click's
CliRunner, a few through the installed ``hzd`` script to prove the real entry point.
"""

from __future__ import annotations

import hashlib
import os
import shutil
import subprocess
import sys
from collections import Counter
from pathlib import Path

import pytest
from click.testing import CliRunner

from hzd_cli.cli.main import hzd
from tests.support.bad_inputs import CLASSES, Case, all_cases, make_workspace, written_config

CASES = all_cases()
HZD = Path(sys.executable).with_name("hzd")


@pytest.fixture(scope="module")
def template(tmp_path_factory) -> Path:
    return make_workspace(tmp_path_factory.mktemp("fuzz") / "ws")


def snapshot(folder: Path) -> dict[str, tuple[str, int]]:
    """Relative path -> (sha256, mtime) of every file below ``folder`` (symlinks as their target text)."""
    found = {}
    for root, dirs, files in os.walk(folder):
        for name in files + [d for d in dirs if Path(root, d).is_symlink()]:
            path = Path(root, name)
            key = str(path.relative_to(folder))
            if path.is_symlink():
                found[key] = (os.readlink(path), 0)
            else:
                found[key] = (hashlib.sha256(path.read_bytes()).hexdigest(), path.stat().st_mtime_ns)
        dirs[:] = [d for d in dirs if not Path(root, d).is_symlink()]
    return found


def prepared(case: Case, template: Path, folder: Path) -> tuple[Path, list[str]]:
    """A fresh copy of the workspace and the case's arguments, its @-tokens written as YAML files."""
    shutil.copytree(template, folder, symlinks=True)
    args = [str(written_config(a, folder).name) if a.startswith("@") else a for a in case.args]
    return folder, args


def check_outcome(case: Case, code: int, stdout: str, stderr: str) -> None:
    """Non-zero exit, one error line (hzd's 'error: ...' with at most a hint, or click's usage error), the
    expected text in it, no traceback, nothing megabytes long."""
    assert code != 0, f"exit 0:\n{stdout}\n{stderr}"
    assert "Traceback" not in stdout + stderr, stderr
    assert len(stderr) < 2000, stderr[:2000]
    lines = stderr.strip().splitlines()
    errors = [line for line in lines if line.startswith(("error: ", "Error: "))]
    assert len(errors) == 1, stderr
    if lines[0].startswith("error: "):
        assert all(line.startswith("  hint: ") for line in lines[1:]), stderr
    assert case.expect in errors[0], stderr


def test_every_class_has_cases_and_there_are_enough():
    counts = Counter(c.kind for c in CASES)
    assert set(counts) == set(CLASSES) and sum(counts.values()) >= 150, counts
    assert len({c.args for c in CASES}) == len(CASES), "a case is listed twice"


@pytest.mark.parametrize("case", CASES, ids=lambda c: c.id)
def test_bad_input_is_one_clear_error_and_touches_no_file(case, template, tmp_path, monkeypatch):
    folder, args = prepared(case, template, tmp_path / "ws")
    monkeypatch.chdir(folder)
    before = snapshot(folder)
    result = CliRunner().invoke(hzd, args)
    assert result.exception is None or isinstance(result.exception, SystemExit), repr(result.exception)
    check_outcome(case, result.exit_code, result.stdout, result.stderr)
    assert snapshot(folder) == before


SUBPROCESS_CASES = [c for c in CASES if c.args in {
    ("fit", "s.csv", "-o", "s.csv"), ("simulate", "optimize.h5", "-o", "optimize.h5"),
    ("prepare-data", "t.txt", "-o", "t.txt"), ("simulate", "data-optimize.h5", "-o", "new.h5"),
}]


@pytest.mark.parametrize("case", SUBPROCESS_CASES, ids=lambda c: c.id)
def test_the_installed_script_behaves_the_same(case, template, tmp_path):
    assert len(SUBPROCESS_CASES) == 4
    folder, args = prepared(case, template, tmp_path / "ws")
    before = snapshot(folder)
    done = subprocess.run([str(HZD), *args], cwd=folder, capture_output=True, text=True, timeout=60)
    check_outcome(case, done.returncode, done.stdout, done.stderr)
    assert snapshot(folder) == before
