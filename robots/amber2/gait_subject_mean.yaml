# AMBER2's three-domain gait for the mean subject (Zhao Appendix A: HIO on the closed loop,
# hzd_cli/model/human_inspired_optimization.py), written by `hzd optimize --subject
# data/subject_mean.csv --robot amber2 --epsilon 10 --start GAIT`, warm-started from earlier
# solutions of the same problem (with its cost phase, cost (57) 43.2 -> 12.2). The start of
# `hzd reproduce zhao2016 --fast` and of warm starts (`hzd optimize --start`); `hzd simulate`
# and `hzd stability` read it directly.
robot: amber2
actuation: multi_domain
epsilon: 10.0
subject: data/subject_mean.csv
velocity_output: p_hip_lin
v_hip: 0.8675044878208589
outputs:
  theta_sa:
    function: ecwf
    params:
    - -0.1902790843180263
    - 15.786376298921624
    - -0.24847767806206628
    - 15.689578430407035
    - -0.14747768659104513
    - 6.197606916069265
    - 0.14237873294814796
  theta_sk:
    function: ecwf
    params:
    - 0.34250702073239353
    - 16.230519007789773
    - 0.008947182872071052
    - -0.6900384639931727
    - -0.4847564074420794
    - 15.742489771069097
    - 0.18491242034621277
  theta_tor:
    function: ecwf
    params:
    - 0.009936417048053973
    - 20.519621172648243
    - -0.005265617527260084
    - 3.933570208534623
    - -0.011534236788642864
    - 8.539357932090061
    - -0.014339395262314389
  theta_nsf:
    function: ecwf
    params:
    - -0.19883488995637674
    - 5.835287827401929
    - -0.21258873041911916
    - -1.394504325430058
    - 0.3262408935831135
    - 14.58897709129929
    - -0.26762032810101555
  theta_nsk:
    function: ecwf
    params:
    - -0.09773055750746137
    - 11.883112139060618
    - 0.0026748431040881414
    - -4.262186044546937
    - -0.23753265321351633
    - 13.71050885372993
    - 0.7511514033915455
  theta_hip:
    function: ecwf
    params:
    - 0.11148747963424795
    - 11.17125738625741
    - 0.022058856257331942
    - -0.19723616970022448
    - 0.494558988500327
    - 4.98750351548358
    - -0.19493997718785452
tau_offset: -0.21900350192521864
initial_state:
  q:
  - 0.09383874177933871
  - 0.8745427484391872
  - -0.015937215001958636
  - -0.2572781389565717
  - 0.16349039165482235
  - 0.29649142114955584
  - 0.29968608596968677
  - 0.042663033634054374
  - -0.19537803794281514
  v:
  - 0.8852731129667435
  - 0.03172957352299619
  - -0.0934474190454909
  - -0.17991663641859168
  - 1.3313642811103508
  - -0.16728401151848496
  - 0.3662566087778232
  - 8.77971252573683
  - 8.469223980336196
