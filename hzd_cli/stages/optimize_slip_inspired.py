"""``hzd optimize`` on a robot whose reference is a SLIP gait (``reference: slip``, ATRIAS):
Zhao's SLIP-inspired optimization (63), Appendix B.

The reference is the stable SLIP walking gait of ``hzd slip`` with its default parameters
(ATRIAS's mass, leg stiffness and rest length), written beside the artifact; the start is
:func:`~hzd_cli.model.optimization.slip_inspired.kinematic_start` (a SLIP-like motion of the
legs with ECWF fits of the four motor outputs of Zhao Ex. 10) with ``--from-scratch``, else
``--start GAIT`` or the robot's shipped gait (robot YAML ``start:``). The
artifact is the multi-domain ``optimize`` artifact (:mod:`hzd_cli.stages.multi_domain_result`)
without human data; its curves hold the robot's and the SLIP's centre-of-mass paths (Fig. 11d).
It is written only for a gait that the product's simulator walks back to its x^- and whose Poincare
map is stable at ``--epsilon`` (:func:`~hzd_cli.model.optimization.design_check.check_orbit`): (63) has
no stability row, and the orbit does not depend on eps while its stability does (docs/multi_domain.md).
"""

from __future__ import annotations

import logging
from pathlib import Path

from hzd_cli.errors import ConfigError, InfeasibleError
from hzd_cli.io.config import as_dict
from hzd_cli.io.gait_file import GaitSpec
from hzd_cli.io.robot_library import RobotChoice
from hzd_cli.model.dynamics.hybrid_system import HybridSystem
from hzd_cli.model.optimization.design_check import CHECK_STEPS, DesignCheck, check_orbit
from hzd_cli.model.optimization.multi_domain import MultiDomainResult
from hzd_cli.model.optimization.slip_inspired import (
    OUTPUTS,
    kinematic_start,
    optimize_slip_inspired,
)
from hzd_cli.model.simulation.closed_loop import ClosedLoop
from hzd_cli.stages.multi_domain_result import MULTI_DOMAIN_TOL, MultiDomainOptimizeResult
from hzd_cli.stages.optimize_inputs import warm_start
from hzd_cli.stages.slip_gait import SlipConfig, slip_result

log = logging.getLogger(__name__)

#: Sampling rate of the SLIP's CoM path for the cost (59) [Hz] (about 37 samples over a step).
REFERENCE_RATE = 100.0
#: Controller gain [1/s] of the problem's simulated steps, whatever ``--epsilon`` (the command's default):
#: (63)'s solutions lie on PZ, where the closed loop does not depend on eps, but its iterates start off PZ
#: until SC3-SC4 hold, so the solver's path would; fixed, every --epsilon gets the same gait and only the
#: check's verdict differs (docs/multi_domain.md).
SOLVE_EPSILON = 20.0


def run_slip_inspired(config, choice: RobotChoice, system: HybridSystem) -> MultiDomainOptimizeResult:
    """Solve (63) for the default SLIP gait, check the solution, and write the artifact and the SLIP
    reference beside it (neither if it is not solved or fails its check)."""
    missing = [d.name for d in system.domains if tuple(d.spec.outputs or ()) != OUTPUTS]
    if missing:
        raise ConfigError(f"domain '{missing[0]}' of cycle '{system.variant}' does not take the outputs "
                          f"{', '.join(OUTPUTS)} of Zhao Ex. 10, which the SLIP-inspired optimization fits",
                          key="actuation", hint="see robots/atrias/robot.yaml")
    path = config.output or Path("out") / f"slip.{system.robot.name}.optimize.h5"
    reference = path.with_suffix(".slip.h5")
    log.info("hzd optimize: the robot YAML's reference is a SLIP gait ('reference: slip'): the stable walk of "
             "'hzd slip' with its defaults, written to %s with the gait%s", reference,
             "; --subject is not used" if config.subject is not None else "")
    slip = slip_result(SlipConfig(rate=REFERENCE_RATE, output=reference))
    tr = slip.trajectory
    warm = warm_start(config, system)
    if warm is not None:
        start = (system.gait_for(warm.gait), warm.initial_state)
    else:
        start = kinematic_start(system, (tr.t, tr.x, tr.z, tr.liftoff_time), slip.gait.step_length)
    result = optimize_slip_inspired(system, (tr.t, tr.x, tr.z), slip.gait.model.touchdown_angle, start,
                                    epsilon=SOLVE_EPSILON, workers=config.workers,
                                    restore_evaluations=config.restore_evaluations,
                                    cost_evaluations=config.max_iterations or 0)
    if not result.success:
        violated = result.violated(MULTI_DOMAIN_TOL)
        listing = "; ".join(f"{k} (by {v:.3g})" for k, v in sorted(violated.items(), key=lambda kv: -kv[1])[:4])
        raise InfeasibleError(f"the SLIP-inspired problem was not solved to {MULTI_DOMAIN_TOL:g} ({result.message}); "
                              f"at the best point: {listing or 'solver did not converge'}",
                              domain=system.domains[-1].name, residuals=violated,
                              hint="raise --restore-evaluations, or start from a gait (--start)")
    check = checked(system, result, config.epsilon)
    spec = GaitSpec(choice, system.variant, result.gait, config.epsilon, None, result.x_minus, None)
    out = MultiDomainOptimizeResult(spec, result, "slip", {}, list(system.robot.coordinates), check)
    slip.write(reference)
    slip.artifact = reference
    out.write(path, as_dict(config), {"slip": reference})
    out.artifact = path
    return out


def checked(system: HybridSystem, result: MultiDomainResult, epsilon: float) -> DesignCheck:
    """The solution's check at ``epsilon`` [1/s] (module docstring); InfeasibleError naming the domain and
    the check's part where it fails."""
    log.info("checking the gait: %d simulated steps and the Poincare map at eps = %g", CHECK_STEPS, epsilon)
    check = check_orbit(ClosedLoop(system, result.gait, epsilon), result.x_minus)
    if not check.passed:
        domain = check.failure.domain if check.failure is not None else system.domains[-1].name
        raise InfeasibleError(f"the SLIP-inspired gait (cost {result.cost:.4f}) failed its check at eps = {epsilon:g}: "
                              f"{check.reason()}", domain=domain,
                              residuals={"step_difference": check.state_difference,
                                         "max_eigenvalue": check.max_eigenvalue},
                              hint="its orbit does not depend on eps, its stability does: try another --epsilon "
                                   "(docs/multi_domain.md), or another start (--start, --from-scratch)")
    return check
