"""The root group ``hzd`` with every subcommand registered.

Every module ``hzd_cli/cli/*_cmd.py`` registers its subcommand on the root group when
imported; this module imports all of them. They import only the stages' options, each
command's body its stage (start-up: docs/performance.md).
"""

from __future__ import annotations

import importlib
import pkgutil

import hzd_cli.cli as _cli_package
from hzd_cli.cli.group import hzd

for _info in sorted(pkgutil.iter_modules(_cli_package.__path__), key=lambda m: m.name):
    if _info.name.endswith("_cmd"):
        importlib.import_module(f"hzd_cli.cli.{_info.name}")

__all__ = ["hzd"]
