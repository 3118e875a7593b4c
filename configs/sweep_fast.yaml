# The fast gait library, run by the tests (tests/integration/test_sweep.py): 2 subjects x 1 output
# combination x 2 hip speeds = 4 items, each one optimization start + the stability check.
#   hzd sweep configs/sweep_fast.yaml --workers 2          # -> out/sweep/sweep_fast.h5
#   hzd library out/sweep/sweep_fast.h5 --speed 1.05       # interpolated between 1.0 and 1.1, checked

sweep:
  base:                             # optimize-phzd options every item shares
    robot: kneed_biped
    actuation: full
    starts: 1
  axes:                             # the items are the product of these
    subject: [data/subject1.csv, data/subject3.csv]
    outputs: [Y1]
    speed: [1.0, 1.1]               # required hip velocity v_hip [m/s]
  stability:                        # a fast library: the Poincare map at integrator tolerance 1e-6
    verify: false                   # (docs/performance.md: the same eigenvalues, in less time)
    rtol: 1.0e-6
    atol: 1.0e-6
