"""The ``--outputs`` option of the stages that fit or optimize walking functions."""

from __future__ import annotations

from hzd_cli.errors import ConfigError
from hzd_cli.model.outputs.definitions import parse_output_selection


#: The outputs when neither a flag nor the robot YAML names them: Ames 2011's.
DEFAULT_OUTPUTS = "Y1"


def selected_outputs(text: str | None) -> tuple[str, ...]:
    """Output names from ``all``, ``Y1``..``Y6`` or ``a,b,c`` (None: :data:`DEFAULT_OUTPUTS`);
    ConfigError (key ``outputs``) for an unknown one."""
    try:
        return parse_output_selection(text or DEFAULT_OUTPUTS)
    except KeyError as error:
        raise ConfigError(str(error.args[0]), key="outputs",
                          hint="use 'all', Y1..Y6 or output names such as p_hip,theta_sk") from None
