# AMBER2's gait for the mean subject by direct collocation, written by `hzd optimize --robot amber2
# --from-scratch` from the human fit (8 Hermite-Simpson intervals per domain, refined onto 16; eps = 20):
# cost (57) 6.2886, checked by the simulator (designed minus simulated step 4.4e-4) and the Poincare map
# (largest |lambda| 0.0006). robot.yaml's `design:`: hzd optimize's collocation start for the mean subject
# (other subjects start from their own fits), since the design from the fit is path-dependent at rounding
# level (docs/collocation.md).
robot: amber2
actuation: multi_domain
epsilon: 20.0
subject: data/subject_mean.csv
velocity_output: p_hip_lin
v_hip: 0.9511699433229239
outputs:
  theta_sa:
    function: ecwf
    params:
    - -0.36731612050185075
    - 0.6415916416499114
    - -13.734147262476618
    - 11.382362013070464
    - 0.05074183601599748
    - -13.24154444716569
    - 0.2603742568245372
  theta_sk:
    function: ecwf
    params:
    - 0.05039687030524235
    - 12.021804599264472
    - 0.137146058970453
    - 7.75155080545207
    - -0.05361188731531152
    - 17.341093889537607
    - 0.1444733795886908
  theta_tor:
    function: ecwf
    params:
    - -0.004671342210833953
    - 59.726231827438056
    - -0.004137541584332934
    - 35.482578822574226
    - 0.004777052661379596
    - 18.91632276026317
    - -0.0012262375568096028
  theta_nsf:
    function: ecwf
    params:
    - -8.831287702930249
    - 1.287804282775597
    - -5.972114131920993
    - 0.5437145507989115
    - 0.4526487747253213
    - 15.414480308155065
    - 8.190627727245438
  theta_nsk:
    function: ecwf
    params:
    - -0.27169928195006887
    - 10.276433172421362
    - 0.31341535477677573
    - -0.7708191967135921
    - -0.05511366161408874
    - 28.434825417019603
    - 0.6293255793568838
  theta_hip:
    function: ecwf
    params:
    - -2.7371008722553345
    - -0.18570619097604554
    - -13.851152959372918
    - -2.045349647345325
    - 0.04793972950748494
    - 23.648273664113
    - 3.3854916618367996
tau_offset: -0.2411775159442128
initial_state:
  q:
  - 0.3834520274655776
  - 0.8718819030054415
  - -0.0011205271062468519
  - -0.2880095440686119
  - 0.20132993994820278
  - 0.3024488101635537
  - 0.3608327149277448
  - 0.14125836257861873
  - -0.056200027661306926
  v:
  - 1.1116326265437373
  - -0.049053242304327636
  - 0.09939231638843624
  - -1.5437552404469712
  - -0.4605736818329843
  - -0.6747521051324071
  - -0.9646255939959
  - 2.5928283582590583
  - 7.3969661632749215
