"""The multi-domain optimize stage's start: the robot's shipped gait unless told otherwise."""

from pathlib import Path

import numpy as np
import pytest
import yaml

from hzd_cli.io.gait_file import load_gait
from tests.support.amber2 import MEAN, SHIPPED_GAIT, amber2


def test_amber2_starts_from_its_shipped_gait_unless_told_otherwise(tmp_path: Path):
    """The robot YAML's start: is the default start; --start overrides it, --from-scratch drops it
    (the human fit), and a start gait without its state on the guard is refused naming 'start'."""
    from hzd_cli.errors import ConfigError
    from hzd_cli.stages.optimize import OptimizeConfig
    from hzd_cli.stages.optimize_multi_domain import warm_start
    system = amber2()
    default = warm_start(OptimizeConfig(subject=MEAN, robot="amber2"), system)
    assert default is not None and np.allclose(default.initial_state, load_gait(SHIPPED_GAIT).initial_state)
    assert warm_start(OptimizeConfig(subject=MEAN, robot="amber2", from_scratch=True), system) is None
    data = yaml.safe_load(SHIPPED_GAIT.read_text())
    data.pop("initial_state")
    other = tmp_path / "no_state.yaml"
    other.write_text(yaml.safe_dump(data))
    with pytest.raises(ConfigError) as error:
        warm_start(OptimizeConfig(subject=MEAN, robot="amber2", start=other), system)
    assert error.value.key == "start"


def test_a_robot_without_subject_takes_its_yaml_reference_subject():
    """hzd optimize --robot amber2 (no --subject) fits the robot YAML's reference subject; a given
    --subject wins; a robot whose YAML names none keeps None (and the stage asks for one)."""
    from hzd_cli.stages.optimize import OptimizeConfig
    from hzd_cli.stages.optimize_inputs import with_reference_subject
    description = amber2().robot.description
    config = with_reference_subject(OptimizeConfig(robot="amber2"), description)
    assert config.subject is not None and config.subject.resolve() == MEAN.resolve()
    given = Path("data/subject2.csv")
    assert with_reference_subject(OptimizeConfig(robot="amber2", subject=given), description).subject == given
    from hzd_cli.io.robot_file import load_robot_description
    from hzd_cli.io.robot_library import ROBOTS_DIR
    atrias = load_robot_description(ROBOTS_DIR / "atrias" / "robot.yaml")
    assert with_reference_subject(OptimizeConfig(robot="atrias"), atrias).subject is None


def test_an_output_whose_human_reference_is_constant_has_no_correlation_in_the_report():
    """AMBER2's torso reference is the human's constant upright (a correlation of NaN): the report says
    so instead of printing nan."""
    from hzd_cli.stages.optimize_multi_domain import correlation_lines

    lines = correlation_lines({"theta_sk": 0.84191, "theta_tor": float("nan")})
    assert lines[1].split() == ["theta_sk", "0.8419"]
    assert "nan" not in "".join(lines) and lines[2].startswith("theta_tor") and "constant" in lines[2]
