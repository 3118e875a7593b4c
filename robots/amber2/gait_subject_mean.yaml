# AMBER2's three-domain gait for the mean subject (Zhao Appendix A: HIO on the closed loop,
# hzd_cli/model/human_inspired_optimization.py), written by `hzd optimize --subject
# data/subject_mean.csv --robot amber2 --epsilon 10 --start GAIT`, warm-started from earlier
# solutions of the same problem (with its cost phase, cost (57) 43.2 -> 12.4). The start of
# `hzd reproduce zhao2016 --fast` and of warm starts (`hzd optimize --start`); `hzd simulate`
# and `hzd stability` read it directly.
robot: amber2
actuation: multi_domain
epsilon: 10.0
subject: data/subject_mean.csv
velocity_output: p_hip_lin
v_hip: 0.8679653974575555
outputs:
  theta_sa:
    function: ecwf
    params:
    - -0.1903283430530663
    - 15.844192364387924
    - -0.24862053359978722
    - 15.715988163150307
    - -0.14744605667997213
    - 6.20032500646434
    - 0.1426987689382079
  theta_sk:
    function: ecwf
    params:
    - 0.34201672776058617
    - 16.230857184060714
    - 0.008771848284254062
    - -0.6915818184593305
    - -0.4856182284089573
    - 15.740613912059503
    - 0.18634397167633082
  theta_tor:
    function: ecwf
    params:
    - 0.010089940895480503
    - 20.54945286996965
    - -0.005252606114771843
    - 3.92820871426219
    - -0.011562841317620549
    - 8.533475629294998
    - -0.014569052153607251
  theta_nsf:
    function: ecwf
    params:
    - -0.19766122184136004
    - 5.764504037148995
    - -0.21553153014162182
    - -1.4008698562725894
    - 0.32400059763749733
    - 14.501232648290719
    - -0.2667205191568914
  theta_nsk:
    function: ecwf
    params:
    - -0.09788547533780403
    - 11.894792028051528
    - 0.003076620329996141
    - -4.259585736498103
    - -0.24042837796439673
    - 13.716211826012039
    - 0.7470362223359382
  theta_hip:
    function: ecwf
    params:
    - 0.11133377276284497
    - 11.067699830617167
    - 0.01610432419830948
    - -0.19572904655913065
    - 0.49745552089002293
    - 4.969089206018836
    - -0.19110662174465903
tau_offset: -0.21878379209951562
initial_state:
  q:
  - 0.09364987266839883
  - 0.8745989890280526
  - -0.016041952571229035
  - -0.2562160829612535
  - 0.1649210214682898
  - 0.2967979136801664
  - 0.2995674030270302
  - 0.04274247102045023
  - -0.19507563077156345
  v:
  - 0.8853881836086319
  - 0.031077869444734
  - -0.09377220185867499
  - -0.1799304508819783
  - 1.3315026266048693
  - -0.16517688078157164
  - 0.37249103226134544
  - 8.834413285638973
  - 8.481086476637751
