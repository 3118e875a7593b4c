"""Summaries as strict JSON: NaN and infinities are null, arrays are lists (what jq and other parsers read)."""

import json
from pathlib import Path

import numpy as np
from click.testing import CliRunner

from hzd_cli.io.json_text import json_text, plain


def _strict(text: str):
    return json.loads(text, parse_constant=lambda word: (_ for _ in ()).throw(ValueError(word)))


def test_undefined_numbers_are_null_and_arrays_lists():
    summary = {"correlations": {"theta_sk": 0.84, "theta_tor": float("nan")}, "eig": np.array([0.5, np.inf]),
               "steps": (1, 2), "path": Path("out/x.h5"), "ok": True, "none": None,
               "n": np.int64(3), "x": np.float64(-np.inf)}
    data = _strict(json_text(summary, sort_keys=True))
    assert data == {"correlations": {"theta_sk": 0.84, "theta_tor": None}, "eig": [0.5, None], "steps": [1, 2],
                    "path": "out/x.h5", "ok": True, "none": None, "n": 3, "x": None}
    assert plain(summary)["correlations"]["theta_tor"] is None


def test_a_commands_json_summary_is_strict_json(tmp_path, monkeypatch):
    """A stage whose summary holds NaN (AMBER2's torso correlation) prints null through --json."""
    import hzd_cli.stages.optimize as stage
    from hzd_cli.cli.main import hzd

    class Outcome:
        def summary(self):
            return {"correlations": {"theta_tor": float("nan")}, "cost": 6.2886}

    monkeypatch.setattr(stage, "run_optimize", lambda config: Outcome())
    result = CliRunner().invoke(hzd, ["optimize", "--robot", "amber2", "--json", "-o", str(tmp_path / "x.h5")])
    assert result.exit_code == 0, result.output
    assert _strict(result.stdout) == {"correlations": {"theta_tor": None}, "cost": 6.2886}
