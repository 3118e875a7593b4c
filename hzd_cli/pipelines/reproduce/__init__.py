"""``hzd reproduce PAPER``: each paper's experiments with the paper's numbers side by side.

* :mod:`~hzd_cli.pipelines.reproduce.papers` – the command's options and the dispatch by paper;
* :mod:`~hzd_cli.pipelines.reproduce.ames2011`, :mod:`~hzd_cli.pipelines.reproduce.jiang2012`,
  :mod:`~hzd_cli.pipelines.reproduce.zhao2016` – one report each;
* :mod:`~hzd_cli.pipelines.reproduce.experiment` – one gait through optimize, simulate, stability;
* :mod:`~hzd_cli.pipelines.reproduce.paper_numbers` – the papers' published numbers;
* :mod:`~hzd_cli.pipelines.reproduce.markdown` – report tables.
"""
