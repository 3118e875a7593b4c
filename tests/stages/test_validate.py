"""hzd validate: the MuJoCo copy of each robot, the PD replay of short walks, and what the check catches."""

import json
import os
import subprocess
import sys
from pathlib import Path

import h5py
import numpy as np
import pinocchio as pin
import pytest
import yaml
from click.testing import CliRunner

from hzd_cli.cli.main import hzd
from hzd_cli.errors import RobotModelError
from hzd_cli.io.config import load_yaml
from hzd_cli.io.published_subjects import published_parameters
from hzd_cli.io.robot_library import load_robot
from hzd_cli.io.video_file import write_video
from hzd_cli.model.dynamics.hybrid_system import HybridSystem
from hzd_cli.model.validation.engine import mujoco_module
from hzd_cli.model.validation.mujoco_model import build_mujoco_robot
from hzd_cli.model.validation.stance_labels import StanceLabels
from hzd_cli.pipelines.run.command import run_pipeline
from hzd_cli.pipelines.run.plan import RunConfig, plan
from tests.support.paths import REPO

AMBER2_GAIT = REPO / "robots" / "amber2" / "gait_subject_mean.yaml"
ATRIAS_GAIT = REPO / "robots" / "atrias" / "gait_slip.yaml"
KNEED_UNDER_GAIT = Path(__file__).with_name("validation_kneed_biped_under.yaml")
ROBOTS = [("amber2", "multi_domain"), ("atrias", "multi_domain"), ("bolt", "under"), ("kneed_biped", "under")]


def _robot(name: str):
    return load_robot(name, published_parameters("ames_s1") if name == "kneed_biped" else None)


def _invoke(*args: str):
    return CliRunner().invoke(hzd, [*map(str, args)], catch_exceptions=False)


@pytest.mark.parametrize("name,variant", ROBOTS)
def test_the_mujoco_copy_has_the_mass_matrix_forces_and_mass_of_hzds_model(name, variant):
    """MuJoCo reads the URDF itself; its dynamics at a random state are Pinocchio's (an independent check)."""
    mj = mujoco_module()
    robot = _robot(name)
    engine = build_mujoco_robot(robot, HybridSystem(robot, variant).domains[0].actuators, 1000.0, 40.0)
    rng = np.random.default_rng(3)
    q, v = rng.uniform(-0.5, 0.5, robot.nq), rng.uniform(-1.0, 1.0, robot.nv)
    data = engine.new_data()
    engine.set_state(data, q, v)
    M = np.zeros((engine.model.nv, engine.model.nv))
    mj.mj_fullM(engine.model, data, M)
    M_pin = pin.crba(robot.model, robot.data, q)
    M_pin = np.triu(M_pin) + np.triu(M_pin, 1).T
    scale = np.max(np.abs(M_pin))
    assert np.max(np.abs(M[np.ix_(engine.qvel, engine.qvel)] - M_pin)) < 1e-7 * scale
    h = pin.nonLinearEffects(robot.model, robot.data, q, v)
    assert np.max(np.abs(data.qfrc_bias[engine.qvel] - h)) < 1e-7 * max(1.0, np.max(np.abs(h)))
    passive = robot.passive_forces(q, v)
    np.testing.assert_allclose(data.qfrc_passive[engine.qvel], passive if passive is not None else 0.0, atol=1e-9)
    assert np.sum(engine.model.body_mass) == pytest.approx(robot.total_mass, rel=1e-8)


def test_relabelling_maps_each_actuator_onto_its_mirror_image():
    robot = _robot("amber2")
    engine = build_mujoco_robot(robot, HybridSystem(robot, "multi_domain").domains[0].actuators, 1000.0, 40.0)
    labels = StanceLabels(robot, engine.columns)
    u = np.arange(1.0, 7.0)
    physical = labels.to_physical(u, odd=True)
    names = dict(zip(engine.actuators, physical))
    assert names["swing_hip"] == 1.0 and names["stance_hip"] == 2.0     # canonical stance hip acts on the right hip
    np.testing.assert_array_equal(labels.to_canonical(physical, odd=True), u)
    assert labels.role("swing_heel", odd=True) == "stance_heel"


def test_an_ankle_torque_against_the_world_is_refused_with_the_reason(tmp_path):
    robot = _robot("kneed_biped")
    with pytest.raises(RobotModelError, match="no physical contact provides"):
        build_mujoco_robot(robot, HybridSystem(robot, "full").domains[0].actuators, 1000.0, 40.0)
    out = tmp_path / "v.h5"
    result = _invoke("validate", REPO / "configs" / "ames2011_table2_s1_gait.yaml", "--steps", "1", "-o", out)
    assert result.exit_code != 0 and "against the world" in result.output and not out.exists()


@pytest.fixture(scope="module")
def amber2(tmp_path_factory):
    """AMBER2's shipped gait exported once (HDF5 and CSV), and its 3-step validation with a video."""
    folder = tmp_path_factory.mktemp("amber2")
    assert _invoke("export-trajectory", AMBER2_GAIT, "--format", "csv", "-o", folder / "traj.csv").exit_code == 0
    result = _invoke("validate", folder / "traj.h5", "--steps", "3", "--video", folder / "walk.mp4",
                     "-o", folder / "ok.h5", "--json")
    assert result.exit_code == 0, result.output
    return folder, json.loads(result.output)


def test_amber2s_shipped_gait_walks_three_steps_in_mujoco_at_hzds_step_time(amber2):
    folder, summary = amber2
    assert summary["passed"] and summary["walked"] == 3 and summary["outcome"] == "walked"
    table = summary["table"]
    times, hzd_times = np.array(table["time"]), np.array(table["hzd_time"])
    assert np.all(np.abs(times - hzd_times) / hzd_times < 0.05)
    assert summary["max_slip"] < 0.01 and summary["max_penetration"] < 0.005
    assert max(summary["tracking_rms"].values()) < 0.02
    assert max(summary["torque_ratio"].values()) <= 1.0 + 1e-9     # the actuators clamp at the YAML's limits
    with h5py.File(folder / "ok.h5") as h5:
        assert h5.attrs["hzd_kind"] == "validation" and bool(h5.attrs["passed"])
        assert h5["samples/q"].shape[1] == 9 and len(h5["strikes/t"]) == 4
    assert (folder / "walk.mp4").read_bytes()[4:8] == b"ftyp"


def test_each_step_is_walked_again_by_hzd_from_the_engine_states_at_its_strike(amber2):
    """hzd's closed loop from the engine's state before each strike (through hzd's impact) and 30 ms after
    it: the first step starts on hzd's fixed point, so it inherits nothing; the shares add up to dT; on
    AMBER2's shipped gait, whose steps agree with hzd's to 0.4 %, each share is a fraction of a percent."""
    _, summary = amber2
    table = {k: np.array(v) for k, v in summary["table"].items()}
    time, hzd_time, pre, rest = table["time"], table["hzd_time"], table["pre_time"], table["rest_time"]
    assert np.all(np.isfinite(pre)) and np.all(np.isfinite(rest)) and len(pre) == 3
    assert abs(pre[0] - hzd_time[0]) < 1e-4 * hzd_time[0]
    shares = summary["shares"]
    assert set(shares) == {"inherited", "strike", "flow"} and max(shares.values()) < 0.01
    np.testing.assert_allclose(shares["flow"], np.max(np.abs(time - rest) / hzd_time))


def test_a_thigh_thirty_percent_heavier_in_mujoco_only_shows_as_divergence(amber2):
    """The wrong copy's steps part from hzd's in the flow, where the two models' dynamics differ: hzd's closed
    loop from the engine's state after each strike no longer ends the step at the engine's time."""
    folder, correct = amber2
    result = _invoke("validate", folder / "traj.h5", "--steps", "3", "--scale-link", "left_thigh=1.3",
                     "-o", folder / "wrong.h5", "--json")
    wrong = json.loads(result.output)
    assert max(wrong["table"]["angle_difference"]) > 3.0 * max(correct["table"]["angle_difference"])
    assert max(wrong["tracking_rms"].values()) > 2.0 * max(correct["tracking_rms"].values())
    assert wrong["shares"]["flow"] > 10.0 * correct["shares"]["flow"] and wrong["shares"]["flow"] > 0.02


def test_a_csv_trajectory_needs_its_gait_and_a_simulate_artifact_can_be_the_reference(amber2, tmp_path):
    folder, _ = amber2
    result = _invoke("validate", folder / "traj.csv", "--steps", "1", "-o", tmp_path / "v.h5")
    assert result.exit_code != 0 and "--gait" in result.output and not (tmp_path / "v.h5").exists()
    assert _invoke("simulate", AMBER2_GAIT, "--steps", "2", "-o", tmp_path / "sim.h5").exit_code == 0
    result = _invoke("validate", folder / "traj.csv", "--gait", AMBER2_GAIT, "--steps", "2",
                     "--reference", tmp_path / "sim.h5", "-o", tmp_path / "v.h5", "--json")
    summary = json.loads(result.output)
    assert str(tmp_path / "sim.h5") in summary["reference"]
    with h5py.File(tmp_path / "sim.h5") as h5:
        ends = [g["t"][-1] for g in h5["segments"].values() if g.attrs["relabels"]]
    np.testing.assert_allclose(summary["table"]["hzd_time"], np.diff([0.0, *ends]), rtol=1e-12)


def test_atrias_walks_two_steps_with_its_springs_and_closures(tmp_path):
    result = _invoke("validate", ATRIAS_GAIT, "--steps", "2", "-o", tmp_path / "v.h5", "--json")
    summary = json.loads(result.output)
    assert summary["walked"] == 2 and summary["outcome"] == "walked", summary["reason"]
    assert summary["max_time_difference"] < 0.05
    assert summary["max_closure_violation"] < 0.1            # rotor rad: 2 mrad of motor angle through the gear of 50


@pytest.fixture(scope="module")
def kneed_under(tmp_path_factory):
    """The under-actuated kneed biped of subject 1 (its gait YAML with the subject's absolute path), and its
    2-step validation under the human-inspired controller."""
    folder = tmp_path_factory.mktemp("kneed_under")
    gait = yaml.safe_load(KNEED_UNDER_GAIT.read_text())
    gait["subject"] = str(REPO / gait["subject"])
    (folder / "gait.yaml").write_text(yaml.safe_dump(gait))
    result = _invoke("validate", folder / "gait.yaml", "--controller", "io", "--steps", "2", "-o", folder / "ok.h5",
                     "--json")
    assert result.exit_code == 0, result.output
    return folder, json.loads(result.output)


def test_the_human_inspired_controller_walks_the_under_actuated_kneed_biped_at_hzds_step_time(kneed_under):
    """PD tracking (54) of this orbit is unstable in hzd's own model; the controller its stability belongs to walks."""
    _, summary = kneed_under
    assert summary["passed"] and summary["walked"] == 2 and summary["controller"] == "io"
    times, hzd_times = np.array(summary["table"]["time"]), np.array(summary["table"]["hzd_time"])
    assert np.all(np.abs(times - hzd_times) / hzd_times < 0.05)
    assert max(summary["tracking_rms"].values()) < 0.01 and summary["max_slip"] < 0.005
    assert max(summary["torque_ratio"].values()) <= 1.0 + 1e-9


def test_a_thigh_thirty_percent_heavier_in_mujoco_only_shows_under_the_human_inspired_controller(kneed_under):
    """The controller's model is hzd's, the engine's copy is wrong: the strikes and the tracking drift apart."""
    folder, correct = kneed_under
    result = _invoke("validate", folder / "gait.yaml", "--controller", "io", "--steps", "2", "--scale-link",
                     "left_thigh_link=1.3", "-o", folder / "wrong.h5", "--json")
    wrong = json.loads(result.output)
    assert max(wrong["table"]["angle_difference"]) > 3.0 * max(correct["table"]["angle_difference"])
    assert wrong["max_time_difference"] > 3.0 * correct["max_time_difference"]


def test_a_machine_without_offscreen_opengl_gets_one_error_and_no_artifact(amber2, tmp_path):
    folder, _ = amber2
    out = tmp_path / "v.h5"
    env = {**os.environ, "MUJOCO_GL": "osmesa"}
    probe = subprocess.run([sys.executable, "-c", "import ctypes.util; print(ctypes.util.find_library('OSMesa'))"],
                           capture_output=True, text=True, env=env)
    if probe.stdout.strip() != "None":
        pytest.skip("this machine has OSMesa, so rendering works with it")
    run = subprocess.run([str(Path(sys.executable).parent / "hzd"), "validate", str(folder / "traj.h5"), "--steps", "1",
                          "--video", str(tmp_path / "w.gif"), "-o", str(out)],
                         capture_output=True, text=True, env=env, cwd=REPO)
    assert run.returncode != 0 and run.stderr.count("error:") == 1
    assert "libosmesa6" in run.stderr and "MUJOCO_GL='osmesa'" in run.stderr
    assert not out.exists() and not (tmp_path / "w.gif").exists()


def test_a_gif_is_written_from_frames(tmp_path):
    frames = [np.full((8, 10, 3), k * 40, dtype=np.uint8) for k in range(3)]
    write_video(tmp_path / "a.gif", frames, 10.0)
    assert (tmp_path / "a.gif").read_bytes()[:6] == b"GIF89a"


def test_hzd_run_validates_the_exported_trajectory_and_make_demo_plans_no_validation(tmp_path):
    config = tmp_path / "run.yaml"
    config.write_text(f"export-trajectory:\n  gait: {ATRIAS_GAIT}\nvalidate:\n  steps: 1\n")
    result = run_pipeline(RunConfig(config=config, output=tmp_path / "out"), progress=lambda line: None)
    assert [s.stage for s in result.stages] == ["export-trajectory", "validate"]
    with h5py.File(tmp_path / "out" / "validate.h5") as h5:
        assert h5.attrs["hzd_kind"] == "validation" and int(h5.attrs["schema_version"]) == 1
    demo = REPO / "configs" / "default.yaml"
    _, jobs = plan(load_yaml(demo), demo, RunConfig(config=demo))
    assert "validate" not in [job.name for job in jobs]
