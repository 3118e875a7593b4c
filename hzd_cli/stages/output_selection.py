"""The ``--outputs`` option of the stages that fit or optimize walking functions."""

from __future__ import annotations

from hzd_cli.errors import ConfigError
from hzd_cli.model.outputs.definitions import parse_output_selection


def selected_outputs(text: str) -> tuple[str, ...]:
    """Output names from ``all``, ``Y1``..``Y6`` or ``a,b,c``; ConfigError (key ``outputs``) for an unknown one."""
    try:
        return parse_output_selection(text)
    except KeyError as error:
        raise ConfigError(str(error.args[0]), key="outputs",
                          hint="use 'all', Y1..Y6 or output names such as p_hip,theta_sk") from None
