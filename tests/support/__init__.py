"""Helpers the tests import (no tests here): paths, synthetic data, robot states, problems.

Fixtures live in the ``conftest.py`` files; plain functions and constants that several test
modules share live here, one module per subject:

* :mod:`tests.support.paths` – the repository root;
* :mod:`tests.support.synthetic` – a synthetic subject with known walking-function parameters;
* :mod:`tests.support.kneed_biped` – states of the kneed biped and edited copies of its files;
* :mod:`tests.support.shipped_robots` – realistic states of AMBER2, ATRIAS and Bolt;
* :mod:`tests.support.amber2` – AMBER2's multi-domain system, human start and HIO problem;
* :mod:`tests.support.figures` – ``hzd plot`` and PNG headers;
* :mod:`tests.support.raw_data` – the raw motion-capture files and a Fukuchi-format writer;
* :mod:`tests.support.sweep` – sweep YAML files.
"""
