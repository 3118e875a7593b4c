"""The ``hzd`` commands: thin click commands over the stages and pipelines (the top layer).

* :mod:`~hzd_cli.cli.main` – the console script's entry point;
* :mod:`~hzd_cli.cli.group` – the root group ``hzd`` the commands register on;
* :mod:`~hzd_cli.cli.command` – a click command generated from a stage's configuration dataclass;
* :mod:`~hzd_cli.cli.progress` – progress lines of long stages on the terminal (``logging``);
* one ``<command>_cmd`` module per command: ``prepare_data``, ``fit``, ``optimize``, ``simulate``,
  ``stability``, ``export`` (``export-trajectory``), ``plot``, ``robot``, ``slip``, ``validate``,
  ``run``, ``sweep``, ``library``, ``reproduce``.
"""
