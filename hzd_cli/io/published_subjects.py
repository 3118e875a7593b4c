"""Published kneed-biped parameter sets (Ames Fig. 2(b): ames_s1..s3; Jiang Table I: jiang_s1..s9,
jiang_mean), read from robots/kneed_biped/published_subjects.yaml."""

from __future__ import annotations

import yaml

from hzd_cli.io.shipped_files import ROBOTS_DIR
from hzd_cli.model.robot.kneed_biped import KneedBipedParameters

PUBLISHED_FILE = ROBOTS_DIR / "kneed_biped" / "published_subjects.yaml"


def published_table() -> dict[str, dict]:
    """All published parameter sets, name -> {m_h, m_t, m_c, L_t, L_c [kg, m], source}."""
    data = yaml.safe_load(PUBLISHED_FILE.read_text())
    return data["subjects"]


def published_parameters(name: str, placement: str = "ames") -> KneedBipedParameters:
    """One published parameter set (KeyError naming the known sets if ``name`` is unknown)."""
    table = published_table()
    if name not in table:
        raise KeyError(f"unknown published subject {name!r}; known: {', '.join(table)}")
    row = table[name]
    return KneedBipedParameters(name, row["m_h"], row["m_t"], row["m_c"], row["L_t"], row["L_c"], placement,
                                row["source"])
