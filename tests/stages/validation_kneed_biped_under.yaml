# The under-actuated kneed biped of subject 1 (no ankle torque), Y1: written from the artifact of
#   hzd optimize --subject data/subject1.csv --actuation under  (cost (11) 4.4666, 639 s)
# so that the validation tests replay it without the optimization (docs/validation.md).
robot: kneed_biped
actuation: under
epsilon: 20.0
subject: data/subject1.csv
placement: ames
velocity_output: p_hip
v_hip: 0.8958406374026695
outputs:
  m_nsl:
    function: cwf
    params:
    - 0.05855603973250222
    - 9.274944739141196
    - 0.1204661640005417
    - -2.9303094895383066
    - 0.1956649783858382
  theta_sk:
    function: cwf
    params:
    - 0.1190958945934898
    - 0.32835878548919856
    - 28.717371082401588
    - 20.517657647728047
    - 0.19450989743257338
  theta_nsk:
    function: cwf
    params:
    - -0.49395943999571457
    - 12.57677778800721
    - 0.05626331909978778
    - -0.60268283120679
    - 0.6892653294345097
tau_offset: -0.17299160377840994
initial_state:
  q:
  - 0.19938143557011645
  - 0.7842838371345991
  - -0.14800531094785585
  - 0.1953058894387949
  - 0.37920761277164594
  - 0.3136057920260633
  v:
  - 0.8958406374026695
  - -0.2271497474255515
  - -1.1495485082863504
  - -0.014485663298856933
  - -0.7372380102318856
  - -6.722664914993348
