"""``hzd slip``: a stable walking gait of the spring-mass (SLIP) model, Zhao Sect. II-B."""

from __future__ import annotations

from hzd_cli.cli.command import StageResult, stage_command
from hzd_cli.cli.group import hzd
from hzd_cli.stages.slip_gait_config import SlipConfig


@stage_command(hzd, "slip", SlipConfig, "slip", help="""Stable walking gait of the bipedal spring-mass (SLIP) model.

The reference model of ATRIAS's gait (Zhao Sect. II-B eq. (1), Fig. 5; Geyer et al. 2006):
a point mass on two massless spring legs; the swing leg lands at the touch-down angle, the
trailing leg lifts off at its rest length; energy is conserved. Finds the symmetric
periodic walks at the touch-down angle (or, with --search, over a grid of angles, keeping
the most stable) at the given energy or mean speed, their stability from the eigenvalues
of the 2 x 2 Jacobian of the return map at vertical leg orientation (checked against a
perturbed walk), and writes the centre-of-mass trajectory of one step (touch-down to
touch-down, sampled at --rate) for the SLIP-inspired optimization (Zhao (59)). The
defaults approximate ATRIAS: 58.19 kg, 0.9 m legs, 43.35 kN/m.""")
def slip(config: SlipConfig) -> StageResult:
    """Import the stage only when the command runs (start-up: docs/performance.md)."""
    from hzd_cli.stages.slip_gait import run_slip

    return run_slip(config)
