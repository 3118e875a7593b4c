"""Start-up of the command line: ``hzd --version`` and every ``--help`` import no stage and no heavy library."""

from __future__ import annotations

import importlib.util
import json
import subprocess
import sys
from importlib import metadata

from click.testing import CliRunner

from hzd_cli.cli.main import hzd
from hzd_cli.model.stability.poincare import DEFAULT_STEP
from hzd_cli.stages.stability_config import StabilityConfig

#: Libraries a stage imports and the command line must not (each costs 0.05-1.4 s at start-up).
HEAVY = ("numpy", "scipy", "h5py", "pinocchio", "casadi", "mujoco", "matplotlib", "trimesh", "yourdfpy",
         "dask", "distributed", "ezc3d")

#: Runs every command's --help in one fresh interpreter and prints the heavy modules it imported.
PROBE = """
import json, sys
from hzd_cli.cli.main import hzd
for name, command in hzd.commands.items():
    paths = [[name]] + [[name, sub] for sub in getattr(command, "commands", {})]
    for path in paths:
        try:
            hzd.main(path + ["--help"], standalone_mode=False)
        except SystemExit:
            pass
try:
    hzd.main(["--version"], standalone_mode=False)
except SystemExit:
    pass
print(json.dumps(sorted(sys.modules)))
"""


def is_heavy(module: str) -> bool:
    """A heavy library, or a stage or pipeline module (not a package) other than the options (``*config``)."""
    if any(module == h or module.startswith(h + ".") for h in HEAVY):
        return True
    if not module.startswith(("hzd_cli.stages.", "hzd_cli.pipelines.")) or module.endswith("config"):
        return False
    return importlib.util.find_spec(module).submodule_search_locations is None


def test_help_and_version_import_no_stage_and_no_heavy_library():
    done = subprocess.run([sys.executable, "-c", PROBE], capture_output=True, text=True, check=True)
    imported = json.loads(done.stdout.splitlines()[-1])
    assert "hzd_cli.stages.fit_config" in imported
    assert [m for m in imported if is_heavy(m)] == []


def test_version_names_the_installed_libraries():
    result = CliRunner().invoke(hzd, ["--version"])
    assert result.exit_code == 0, result.output
    lines = result.output.splitlines()
    assert lines[0].startswith("hzd ")
    for name in ("numpy", "scipy", "pin", "casadi", "mujoco"):
        assert any(line.startswith(f"{name} {metadata.version(name)}") for line in lines), (name, lines)
    casadi_line = next(line for line in lines if line.startswith("casadi "))
    assert "IPOPT 3." in casadi_line


def test_the_stability_option_default_is_the_models_step():
    assert StabilityConfig.__dataclass_fields__["step"].default == DEFAULT_STEP
