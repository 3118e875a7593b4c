# Experiment: Zhao et al. 2016, Appendix A / Ex. 13 -- AMBER2's three-domain human-inspired gait on
# the mean subject (all nine Fukuchi et al. 2018 trials pooled): designed by direct collocation
# (AMBER2's method; docs/collocation.md) from the robot YAML's design of that subject, 10 steps,
# stability, the exported trajectory and the figures (outputs against the human data, Fig.
# 11a-b). The gain is hzd's eps = 20, as in `make reproduce-zhao2016`: the collocation's rows hold
# the closed loop at its eps, and the shipped design is one at 20 (Zhao's AMBER2 used 10). To design the gait from the human fit instead, as `make reproduce-zhao2016`
# does, add `from_scratch: true` (about 1.5-2 min; docs/limits.md).
#   hzd run configs/zhao2016_amber2.yaml

optimize-phzd:
  subject: data/subject_mean.csv
  robot: amber2

simulate:
  steps: 10

stability: {}

export-trajectory:
  format: csv

figures: {}
