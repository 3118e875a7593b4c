# Experiment: Zhao et al. 2016, Appendix A / Ex. 13 -- AMBER2's three-domain human-inspired gait on
# the mean subject (all nine Fukuchi et al. 2018 trials pooled): the HIO problem warm-started from
# the shipped solution, 10 steps, stability, the exported trajectory and the figures (outputs against
# the human data, Fig. 11a-b). To design the gait from the human fit instead (direct collocation,
# as `make reproduce-zhao2016` does; docs/collocation.md), drop `start` and
# `max_iterations` and set `from_scratch: true`.
#   hzd run configs/zhao2016_amber2.yaml

optimize-phzd:
  subject: data/subject_mean.csv
  robot: amber2
  epsilon: 10
  start: robots/amber2/gait_subject_mean.yaml
  max_iterations: 0

simulate:
  steps: 10

stability: {}

export-trajectory:
  format: csv

figures: {}
