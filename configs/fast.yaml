# The fast variant of configs/default.yaml, run by the tests (tests/integration/test_run.py): the same chain
# on subject 1 with one optimization start, 2 simulated steps, the Poincare map at integrator tolerance
# 1e-6 (docs/performance.md: the same eigenvalues, in less time) and no GIF.
#   hzd run configs/fast.yaml           # -> out/run/fast/

prepare-data:
  raw: [data/raw/fukuchi2018/WBDS01walkO01Cmkr.txt]
  forces: [data/raw/fukuchi2018/WBDS01walkO01Cgrf.txt]
  subject-name: subject1

fit-human:
  outputs: Y1

optimize-phzd:
  outputs: Y1
  actuation: full
  starts: 1

simulate:
  steps: 2

stability:
  rtol: 1.0e-6
  atol: 1.0e-6

export-trajectory:
  rate: 500

figures:
  gif: false
