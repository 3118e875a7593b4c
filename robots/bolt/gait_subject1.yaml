# Bolt's gait for subject 1 (single support, no ankle torque; base upright through theta_tor),
# written by `hzd optimize --robot bolt --subject data/subject1.csv`: direct collocation on 24
# Hermite-Simpson intervals (robot.yaml's optimize:), human-data cost (57) 2.7003, checked by the
# simulator (designed minus simulated step 1.1e-3) and the Poincare map (largest |lambda| 0.712). Written
# before the collocation bounded the walking functions' rates (2026-12-25); that command now gives 2.7667.
# `hzd simulate`, `hzd stability` and `hzd validate` read it directly (README.md: Gait).
robot: bolt
actuation: under
epsilon: 20.0
subject: data/subject1.csv
velocity_output: p_hip
v_hip: 0.5059957498298399
outputs:
  m_nsl:
    function: cwf
    params:
    - 0.02589785790773668
    - 14.050638667884032
    - 0.07648833568962364
    - -6.1434850728824255
    - 0.22760136012937066
  theta_sk:
    function: cwf
    params:
    - 0.021369040392972685
    - 14.85836850602731
    - 0.22959891085374484
    - 6.042121176532553
    - 0.19992663347810927
  theta_nsk:
    function: cwf
    params:
    - -0.50635376416959
    - 17.83919986383993
    - 0.09949991593391147
    - -0.506366980659625
    - 0.6947415512912585
  theta_tor:
    function: cwf
    params:
    - -0.011965582025565769
    - 34.25299482110214
    - -0.010489390258762108
    - 0.6795435667377115
    - -0.001607380643680767
tau_offset: -0.09508467353934855
initial_state:
  q:
  - 0.09837961901828843
  - 0.42461200756629425
  - -0.01357296266924651
  - 0.1405024673411509
  - 0.18838778712166865
  - -0.36573616965112354
  - 0.22129567387108195
  v:
  - 0.6128001552103636
  - -0.16293288308347154
  - -0.10326455245628063
  - 1.259094868018523
  - 0.44016074112622705
  - 3.408243136993493
  - 8.50021941596957
