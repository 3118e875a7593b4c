"""The text ``hzd validate`` prints: the verdict, the walk's figures, and one line per step."""

from __future__ import annotations

from typing import Any

import numpy as np

from hzd_cli.model.validation.step_attribution import SETTLE

HEADER = (f"{'step':>4} {'T [s]':>7} {'T_hzd':>7} {'dT [%]':>7} {'inh. [%]':>8} {'strike':>7} {'flow':>7} {'L [m]':>7} "
          f"{'L_hzd':>7} {'|dq| [rad]':>10} {'rms [rad]':>9} {'|u| [N m]':>9} {'slip [mm]':>9} {'pen. [mm]':>9} "
          f"{'impact [ms]':>11}")


def report_lines(result: Any) -> list[str]:
    """Lines of the report of a :class:`~hzd_cli.stages.validate.ValidateResult`."""
    s, config = result.summary_, result.config
    verdict = "PASSED" if s.passed else "FAILED"
    gains = f"eps {result.loop.epsilon:g}" if config.controller == "io" else f"kp {config.kp:g}, kd {config.kd:g}"
    lines = [f"{verdict}: MuJoCo replay of '{result.spec.robot.robot}' ({result.spec.actuation}), {config.controller} "
             f"({gains}): walked {s.walked} of {s.steps} steps"
             + (f"; {s.outcome}: {s.reason}" if s.outcome != "walked" else "") + f" ({result.seconds:.1f} s)",
             f"reference: {result.reference}"]
    if len(s.table.time):
        lines.append(f"step time [s]: engine {np.min(s.table.time):.4f} .. {np.max(s.table.time):.4f}, hzd "
                     f"{np.min(s.table.hzd_time):.4f} .. {np.max(s.table.hzd_time):.4f}; largest difference "
                     f"{100 * s.max_time_difference:.2f} % (tolerance {100 * s.stride_tolerance:g} %)")
        lines.append(f"dT = inherited + strike + flow: hzd's closed loop walking each step from the engine's state "
                     f"before its strike and {1e3 * SETTLE:g} ms after; largest shares "
                     + ", ".join(f"{k} {100 * v:.2f} %" for k, v in s.shares.items()))
    lines += [
        "tracking error rms [rad]: " + ", ".join(f"{k} {v:.2e}" for k, v in s.tracking_rms.items()),
        "largest torque [N m]: " + ", ".join(f"{k} {v:.1f} ({100 * s.torque_ratio[k]:.0f} %)"
                                            for k, v in s.max_torque.items()),
        f"contacts: largest slip {1e3 * s.max_slip:.2f} mm (limit {1e3 * config.slip_limit:g} mm), largest "
        f"penetration {1e3 * s.max_penetration:.2f} mm, impact duration {1e3 * s.impact_duration[0]:.1f} ms mean, "
        f"{1e3 * s.impact_duration[1]:.1f} ms max (hzd: 0)"]
    if result.loop.robot.closure_matrix.size:
        lines.append(f"loop closures: largest violation {s.max_closure_violation:.2e} rad")
    lines.append(HEADER)
    lines += [_row(s.table, k) for k in range(len(s.table.time))]
    return lines


def _row(table: Any, k: int) -> str:
    t, th, tp, tr = table.time[k], table.hzd_time[k], table.pre_time[k], table.rest_time[k]
    return (f"{k + 1:>4} {t:>7.4f} {th:>7.4f} {100 * (t - th) / th:>+7.2f} {100 * (tp - th) / th:>+8.2f} "
            f"{100 * (tr - tp) / th:>+7.2f} {100 * (t - tr) / th:>+7.2f} {table.length[k]:>7.4f} "
            f"{table.hzd_length[k]:>7.4f} {table.angle_difference[k]:>10.2e} {table.tracking_rms[k]:>9.2e} "
            f"{table.max_torque[k]:>9.1f} {1e3 * table.slip[k]:>9.2f} {1e3 * table.penetration[k]:>9.2f} "
            f"{1e3 * table.impact_duration[k]:>11.1f}")
