# Experiment: Zhao et al. 2016, Appendix B / Ex. 14 -- ATRIAS's two-domain SLIP-inspired gait (its
# reference: the stable SLIP walking gait of `hzd slip` with ATRIAS's mass, leg stiffness and rest
# length; no human data), warm-started from the robot's start (hzd's own design from the kinematic
# SLIP-like start; `from_scratch: true` redesigns it: about 6 minutes, docs/performance.md), at Zhao's
# eps = 100, where its Poincare map is stable (docs/multi_domain.md), 10 steps, stability, the exported
# trajectory and the figures (Fig. 11d: the CoM path against the SLIP's).
#   hzd run configs/zhao2016_atrias.yaml

optimize-phzd:
  robot: atrias
  epsilon: 100
  start: robots/atrias/gait_slip_eps100.yaml
  max_iterations: 0

simulate:
  steps: 10

stability: {}

export-trajectory:
  format: csv

figures: {}
