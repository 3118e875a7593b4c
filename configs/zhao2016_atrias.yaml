# Experiment: Zhao et al. 2016, Appendix B / Ex. 14 -- ATRIAS's two-domain SLIP-inspired gait (its
# reference: the stable SLIP walking gait of `hzd slip` with ATRIAS's mass, leg stiffness and rest
# length; no human data), warm-started from the shipped solution (`from_scratch: true` begins from
# the kinematic SLIP-like start instead: about 5 minutes, docs/performance.md), eps = 50 (Zhao uses 100, where this
# gait is unstable: docs/limits.md), 10 steps, stability, the exported trajectory and the figures (Fig. 11d:
# the CoM path against the SLIP's).
#   hzd run configs/zhao2016_atrias.yaml

optimize-phzd:
  robot: atrias
  epsilon: 50
  start: robots/atrias/gait_slip.yaml
  max_iterations: 0

simulate:
  steps: 10

stability: {}

export-trajectory:
  format: csv

figures: {}
