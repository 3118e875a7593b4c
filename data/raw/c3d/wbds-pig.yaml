# Marker map of data/raw/c3d/WBDS01walkO01C.c3d (Fukuchi WBDS01 with Plug-in Gait style
# labels): the same points as the fukuchi preset, so that its subject file equals the
# one from WBDS01walkO01Cmkr.txt.
description: "WBDS01 C3D sample: hip = GTR, knee = KNE, ankle = ANK, heel = HEE, toe = midpoint of MT1 and MT5; pelvis = PSI midpoint -> ASI midpoint"
pelvis: {right_asis: RASI, left_asis: LASI, right_psis: RPSI, left_psis: LPSI}
hip_centre: {right: RGTR, left: LGTR}
right: {knee: RKNE, ankle: RANK, heel: RHEE, toe: [RMT1, RMT5]}
left: {knee: LKNE, ankle: LANK, heel: LHEE, toe: [LMT1, LMT5]}
