"""The fast paper reproductions are CI's: `.ci/run` runs `make test` and then `make reproduce-fast`, which
runs `hzd reproduce PAPER --fast` for every paper and fails when any of its checks misses
(:mod:`hzd_cli.pipelines.reproduce.checks`).

No reproduction runs here. The tests that ran the fast ames2011 and jiang2012 reproductions (and before
them zhao2016's) repeated exactly the computation `make reproduce-fast` runs again; what they asserted
is now in the reproductions' checks: every gait stable (a stability check per gait, NaN when a stage
failed), the non-HZD gait's first-step joint speed above 12 rad/s, Y6 ranked first, the report quoting
Table 2's cost of subject 1 and Table III's cost of Y6 (ames2011.py, jiang2012.py), and zhao2016's
:func:`~hzd_cli.pipelines.reproduce.zhao2016.outcome_checks`. tests/pipelines/test_reproduce_checks.py
checks that those checks miss when their part is absent; this module checks that CI still runs them.
"""

import re

from hzd_cli.pipelines.reproduce.config import PAPER_NAMES
from tests.support.paths import REPO


def make_target(name: str) -> list[str]:
    """The recipe lines of a Makefile target."""
    text = (REPO / "Makefile").read_text()
    match = re.search(rf"^{re.escape(name)}:.*\n((?:\t.*\n)+)", text, re.MULTILINE)
    assert match, f"no target {name} in the Makefile"
    return [line.strip() for line in match.group(1).splitlines()]


def test_make_reproduce_fast_runs_every_paper_fast():
    recipe = make_target("reproduce-fast")
    for paper in PAPER_NAMES:
        assert f"$(BIN)/hzd reproduce {paper} --fast" in recipe, paper


def test_ci_runs_the_fast_reproductions_after_the_suite():
    assert "make test && make reproduce-fast" in (REPO / ".ci" / "run").read_text()
