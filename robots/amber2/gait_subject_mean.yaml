# AMBER2's three-domain gait for the mean subject (Zhao Appendix A, HIO with the closed-loop
# construction of hzd_cli/model/human_inspired_optimization.py), written by hzd optimize
# --subject data/subject_mean.csv --robot amber2 --epsilon 10 (warm-started from an earlier
# solution of the same problem). The start of `hzd reproduce zhao2016 --fast` and of warm starts
# (`hzd optimize --start`); `hzd simulate` / `hzd stability` read it directly.
robot: amber2
actuation: multi_domain
epsilon: 10.0
subject: data/subject_mean.csv
velocity_output: p_hip_lin
v_hip: 0.8475827304812505
outputs:
  theta_sa:
    function: ecwf
    params:
    - -0.3265509841473906
    - 10.948402448225014
    - -0.4255131041585768
    - 11.292277406938803
    - -0.056019112298869654
    - 6.900637891595976
    - 0.2208298511769206
  theta_sk:
    function: ecwf
    params:
    - 0.31980219688798805
    - 15.733254521822044
    - -0.05469141899103811
    - -0.9000395492986385
    - -0.5627348638988853
    - 15.292927840292137
    - 0.2962885372546578
  theta_tor:
    function: ecwf
    params:
    - 0.01617854334244387
    - 18.575105524045494
    - -0.0001111780105159989
    - 4.861295315879667
    - -0.012184225936085176
    - 8.354364431019947
    - -0.05703904459045663
  theta_nsf:
    function: ecwf
    params:
    - -0.05514610258979419
    - 9.67229983306276
    - -0.1879115949188548
    - -0.7159257428502498
    - 0.17920744388428972
    - 13.840680786835147
    - -0.22817846077039847
  theta_nsk:
    function: ecwf
    params:
    - -0.0890802060092114
    - 14.26803380733416
    - -0.043957415828396254
    - -4.0568090073800915
    - -0.15753897496407962
    - 14.055562065645498
    - 0.6053140236108407
  theta_hip:
    function: ecwf
    params:
    - -0.015415332019069684
    - 12.231098038910543
    - 0.10182906078390805
    - 0.6089831610758364
    - 0.4543615010962844
    - 4.852892008418316
    - -0.11853498089327023
tau_offset: -0.1960943407265681
initial_state:
  q:
  - 0.05431151401997039
  - 0.8801165720454035
  - -0.05304472718400247
  - -0.17671587388103202
  - 0.15809765945708557
  - 0.28374114104745984
  - 0.31470492325809657
  - 0.053355870243830504
  - -0.1617402452687438
  v:
  - 0.8552954605231653
  - 0.05174448482027542
  - -0.07021365071455911
  - -0.14784057135737966
  - 1.3912261088884024
  - -0.03614017352534933
  - 0.12348558958391571
  - 8.882452860660047
  - 5.161350591639424
