"""Gait libraries: the HDF5 file ``hzd sweep`` fills, and ``hzd library`` that reads it.

Modules, each using only those listed before it:

* :mod:`~hzd_cli.pipelines.library.entry` – one index row: an item's options and outcome
  (:class:`Entry`), the index columns;
* :mod:`~hzd_cli.pipelines.library.families` – families of gaits (the items that differ only
  in speed, seed and starts), their labels, the best gait per speed, the summary table;
* :mod:`~hzd_cli.pipelines.library.library_file` – the file's layout, :class:`Library` (read)
  and :class:`LibraryWriter` (copy-on-write appends), the stored gait (:class:`GaitRecord`);
* :mod:`~hzd_cli.pipelines.library.selection` – a gait for a requested speed: exact,
  interpolated between two stable neighbours and checked, or the nearest; as a gait YAML;
* :mod:`~hzd_cli.pipelines.library.speed_figure` – cost and max |eigenvalue| against speed;
* :mod:`~hzd_cli.pipelines.library.command` – the ``hzd library`` command (config, result, run).
"""
