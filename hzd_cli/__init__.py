"""hzd: provably stable bipedal walking gaits from human data.

Layers, with imports pointing one way only (import-linter contracts in pyproject.toml,
checked by ``make test``; docs/design.md):
``hzd_cli.cli`` (click commands) -> ``hzd_cli.pipelines`` (run, sweep, library, reproduce)
-> ``hzd_cli.stages`` (one function per pipeline stage) -> ``hzd_cli.io`` (config, artifacts,
every file read or written) -> ``hzd_cli.model`` (outputs, robots, hybrid system, controllers,
PHZD, optimization) -> ``hzd_cli.human`` (motion-capture computations, the subject) ->
``hzd_cli.errors`` (the error types every layer raises).
"""

__version__ = "0.1.0"
