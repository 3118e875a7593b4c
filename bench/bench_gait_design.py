"""Bolt's gait design as a user runs it: Theorem 1 (the earlier way) beside direct collocation.

Runs, in one script on the same machine state, ``hzd optimize --robot bolt --subject S`` with
``--method theorem1`` and with the robot YAML's default (collocation, 24 intervals), then
``hzd simulate GAIT --steps 10 --no-unilateral`` on each result, and prints per method: the wall
time of the optimization, its cost (57), and whether the gait walks inside Bolt's torque bounds
with the foot pushing on the ground. Usage: ``.venv/bin/python bench/bench_gait_design.py
[--subject data/subject1.csv]`` (about 6 min on 2 cores).
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from hzd_cli.io.robot_file import load_robot_description
from hzd_cli.io.robot_library import robot_yaml_path

HZD = [str(Path(sys.executable).with_name("hzd"))]   # the console script beside this interpreter


def hzd_json(*args: str, env: dict[str, str] | None = None) -> tuple[dict, float]:
    """One ``hzd`` command with ``--json`` (in environment ``env``, else this one): its summary and wall time [s]."""
    start = time.perf_counter()
    done = subprocess.run([*HZD, *args, "--json"], capture_output=True, text=True, env=env)
    seconds = time.perf_counter() - start
    if done.returncode != 0:
        return {"error": (done.stderr or done.stdout).strip().splitlines()[-1]}, seconds
    return json.loads(done.stdout), seconds


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--subject", default="data/subject1.csv")
    subject = parser.parse_args().subject
    folder = Path(tempfile.mkdtemp(prefix="bench-gait-design-"))
    outputs = load_robot_description(robot_yaml_path("bolt")).optimize["outputs"]   # both methods fit the same
    print(f"{'method':<12}{'wall [s]':>10}{'cost':>10}{'torque / bound':>16}{'pulls':>8}  outcome")
    for method in ("theorem1", "collocation"):
        gait = folder / f"{method}.h5"
        opt, seconds = hzd_json("optimize", "--robot", "bolt", "--subject", subject, "--outputs", outputs,
                                "--method", method, "-o", str(gait))
        if "error" in opt:
            print(f"{method:<12}{seconds:10.1f}{'':>10}{'':>16}{'':>8}  {opt['error']}")
            continue
        sim, _ = hzd_json("simulate", str(gait), "--steps", "10", "--no-unilateral", "-o", str(folder / f"{method}.sim.h5"))
        if "error" in sim:
            print(f"{method:<12}{seconds:10.1f}{opt['cost']:10.4f}{'':>16}{'':>8}  simulate: {sim['error']}")
            continue
        ratio = max(sim.get("torque_limit_ratio", {"": float("nan")}).values())
        print(f"{method:<12}{seconds:10.1f}{opt['cost']:10.4f}{ratio:16.2f}{sim.get('contact_violations', -1):8d}"
              f"  {'walks within the bounds' if ratio <= 1.0 and not sim.get('contact_violations') else 'not a gait of Bolt'}")


if __name__ == "__main__":
    main()
