"""What ``hzd optimize`` starts from: the robot YAML's shipped start gait unless told otherwise, and its
reference subject where none is given."""

from pathlib import Path

import numpy as np
import pytest
import yaml

from hzd_cli.io.gait_file import load_gait
from hzd_cli.io.robot_library import ROBOTS_DIR, load_robot
from hzd_cli.model.dynamics.hybrid_system import HybridSystem
from tests.support.amber2 import MEAN, amber2

ATRIAS_START = ROBOTS_DIR / "atrias" / "gait_slip_eps100.yaml"


def test_atrias_starts_from_its_shipped_gait_unless_told_otherwise(tmp_path: Path):
    """The robot YAML's start: is the default start; --start overrides it, --from-scratch drops it
    (the kinematic start), and a start gait without its state on the guard is refused naming 'start'."""
    from hzd_cli.errors import ConfigError
    from hzd_cli.stages.optimize import OptimizeConfig
    from hzd_cli.stages.optimize_inputs import warm_start
    system = HybridSystem(load_robot("atrias"), "multi_domain")
    default = warm_start(OptimizeConfig(robot="atrias"), system)
    assert default is not None and np.allclose(default.initial_state, load_gait(ATRIAS_START).initial_state)
    assert warm_start(OptimizeConfig(robot="atrias", from_scratch=True), system) is None
    data = yaml.safe_load(ATRIAS_START.read_text())
    data.pop("initial_state")
    other = tmp_path / "no_state.yaml"
    other.write_text(yaml.safe_dump(data))
    with pytest.raises(ConfigError) as error:
        warm_start(OptimizeConfig(robot="atrias", start=other), system)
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
