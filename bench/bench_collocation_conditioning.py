"""How well-conditioned AMBER2's collocation rows are at its design, with y[i] scaled as shipped and like u.

Builds the transcription (8 intervals per domain, eps = 20) from the robot YAML's design, its
closed loop sampled on the mesh, projects it onto the rows, and takes the SVD of the Jacobian of
the rows held there (equalities and crossed ranges) in IPOPT's units (variables over their
scales, rows times their scales). Printed for each scaling of the over-actuated domains' least-norm
multipliers y[i] (u = B^T y): the largest and smallest singular values, how many lie below 1e-4,
1e-3 and 1e-2, and which variable blocks make up the weakest direction. Both scalings run in one
process. Usage: ``.venv/bin/python bench/bench_collocation_conditioning.py [--y-scales 1,37.5]``.
"""

from __future__ import annotations

import argparse
import time

import numpy as np
import scipy.sparse as sp

from hzd_cli.io.gait_file import load_gait
from hzd_cli.io.robot_library import RobotChoice
from hzd_cli.model.dynamics.hybrid_system import HybridSystem
from hzd_cli.model.optimization.collocation import layout as variable_layout
from hzd_cli.model.optimization.collocation.settings import TranscriptionSettings
from hzd_cli.model.optimization.collocation.transcription import GaitTranscription
from hzd_cli.model.optimization.constraint_projection import project
from hzd_cli.model.optimization.gait_search import sampled_step
from hzd_cli.stages.optimize import OptimizeConfig
from hzd_cli.stages.optimize_collocation import reference_of


def transcription(y_scale: float) -> GaitTranscription:
    """AMBER2's transcription at its design's sampled step, y[i] at y_scale (the stage's reference and mesh)."""
    add = variable_layout.VariableLayout.add

    def scaled(self, name, shape, scale=1.0, *args, **kwargs):
        return add(self, name, shape, y_scale if name.startswith("y[") else scale, *args, **kwargs)

    variable_layout.VariableLayout.add = scaled
    try:
        choice = RobotChoice.resolve("amber2")
        system = HybridSystem(choice.build(), "multi_domain")
        design = load_gait(system.robot.description.design)
        reference = reference_of(OptimizeConfig(robot="amber2", subject=system.robot.description.subject), system)
        settings = TranscriptionSettings(epsilon=20.0, intervals=(8, 8, 8))
        guess = sampled_step(system, design.gait, design.initial_state, settings)
        return GaitTranscription(system, reference.template(system), settings, reference.cost, guess)
    finally:
        variable_layout.VariableLayout.add = add


def conditioning(tr: GaitTranscription) -> str:
    """The held rows' singular values at the projected start, and the weakest direction's blocks."""
    x = project(tr, tr.x0).x
    rows, cols = tr.jacobian_structure()
    jacobian = sp.csr_matrix((tr.jacobian_values(x), (rows, cols)), shape=(tr.m, tr.n))
    g = tr.constraints(x)
    held = (tr.lbg == tr.ubg) | (g <= tr.lbg + 1e-9) | (g >= tr.ubg - 1e-9)
    _, s, vt = np.linalg.svd(jacobian[np.flatnonzero(held)].toarray(), full_matrices=False)
    weight = {name: float(np.sum(vt[-1, b.indices.ravel()] ** 2)) for name, b in tr.layout.blocks.items()}
    weakest = ", ".join(f"{n} {w:.0%}" for n, w in sorted(weight.items(), key=lambda kv: -kv[1])[:3])
    below = ", ".join(f"{int(np.sum(s < t))} < {t:g}" for t in (1e-4, 1e-3, 1e-2))
    return (f"{held.sum()} held rows x {tr.n} variables: largest {s[0]:.3g}, smallest {s[-1]:.3g} ({below}); "
            f"weakest direction: {weakest}")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--y-scales", default="1,37.5", help="scales of y[i] to compare (1: as shipped)")
    args = parser.parse_args()
    for text in args.y_scales.split(","):
        start = time.perf_counter()
        line = conditioning(transcription(float(text)))
        print(f"y scale {float(text):g}: {line} ({time.perf_counter() - start:.1f} s)")


if __name__ == "__main__":
    main()
