# Experiment: Zhao et al. 2016, Appendix A / Ex. 13 -- AMBER2's three-domain human-inspired gait on
# the mean subject (all nine Fukuchi et al. 2018 trials pooled): Zhao's HIO problem warm-started from
# the shipped solution, 10 steps, stability, the exported trajectory and the figures (outputs against
# the human data, Fig. 11a-b). To design the gait from the human fit instead (direct collocation,
# AMBER2's default, as `make reproduce-zhao2016` does; docs/collocation.md), drop `method`, `start`
# and `max_iterations`.
#   hzd run configs/zhao2016_amber2.yaml

optimize-phzd:
  subject: data/subject_mean.csv
  robot: amber2
  method: hio
  epsilon: 10
  start: robots/amber2/gait_subject_mean.yaml
  max_iterations: 0

simulate:
  steps: 10

stability: {}

export-trajectory:
  format: csv

figures: {}
