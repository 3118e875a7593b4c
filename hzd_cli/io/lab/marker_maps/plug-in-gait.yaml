# Vicon Plug-in Gait lower body (Vicon, "Plug-in Gait Reference Guide"; Davis et al.
# 1991, Human Movement Science 10:575). Labels without subject prefix. The knee and
# ankle are the lateral markers LKNE/RKNE and LANK/RANK (Plug-in Gait itself offsets
# them medially by half the joint width measured on the subject, which a marker map
# cannot know); the thigh and shank wands LTHI/RTHI, LTIB/RTIB are not needed. The hip
# centre is Harrington et al. 2007's regression from the four pelvis markers (Plug-in
# Gait uses Davis 1991, which needs the measured leg length).
description: "Plug-in Gait: hip = Harrington 2007 from LASI/RASI/LPSI/RPSI, knee = KNE, ankle = ANK, heel = HEE, toe = TOE; pelvis = PSI midpoint -> ASI midpoint"
pelvis: {right_asis: RASI, left_asis: LASI, right_psis: RPSI, left_psis: LPSI}
hip_centre: harrington
right: {knee: RKNE, ankle: RANK, heel: RHEE, toe: RTOE}
left: {knee: LKNE, ankle: LANK, heel: LHEE, toe: LTOE}
