"""What a gait is fitted to: the references of the gait problems (Zhao (52)).

* :mod:`~hzd_cli.model.optimization.references.reference` – the protocol every reference meets;
* :mod:`~hzd_cli.model.optimization.references.human` – human walking data, cost Zhao (57) / Ames (11);

The robot YAML's ``reference`` names one; :data:`REFERENCES` maps the
names to the classes, so that a new reference is one module and one entry.
"""

from hzd_cli.model.optimization.references.human import HumanReference

#: Reference name (robot YAML ``reference``) -> class.
REFERENCES = {"human": HumanReference}
