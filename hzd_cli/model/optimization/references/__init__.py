"""What a gait is fitted to: the references of the gait problems (Zhao (52)).

* :mod:`~hzd_cli.model.optimization.references.reference` – the protocol every reference meets;
* :mod:`~hzd_cli.model.optimization.references.human` – human walking data, cost Zhao (57) / Ames (11).
"""

from hzd_cli.model.optimization.references.human import HumanReference

__all__ = ["HumanReference"]
