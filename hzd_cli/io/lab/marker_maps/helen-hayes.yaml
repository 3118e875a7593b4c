# Helen Hayes marker set as exported by Motion Analysis (Kadaba et al. 1990, J Orthop
# Res 8:383): RASI, LASI, sacral marker SACR (or VSAC in some exports: copy this file
# and rename it), knee KNE, ankle ANK, heel HEE, toe TOE; the thigh and shank wands
# THI, TIB are not needed. Hip centre by Bell et al. 1990 from the ASIS markers.
description: "Helen Hayes: hip = Bell 1990 from RASI/LASI, knee = KNE, ankle = ANK, heel = HEE, toe = TOE; pelvis = SACR -> ASIS midpoint"
pelvis: {right_asis: RASI, left_asis: LASI, sacrum: SACR}
hip_centre: bell
right: {knee: RKNE, ankle: RANK, heel: RHEE, toe: RTOE}
left: {knee: LKNE, ankle: LANK, heel: LHEE, toe: LTOE}
