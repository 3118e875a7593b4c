# Fukuchi et al. 2018 (PeerJ 6:e4640) overground walking trials, WBDSnn...mkr.txt.
# Lateral skin markers as joint points (the LED-at-the-joint setup of Ames 2011).
description: "lateral markers: hip = GTR, knee = Knee, ankle = Ankle, heel = Heel, toe = midpoint of MT1 and MT5; pelvis = PSIS midpoint -> ASIS midpoint, pelvis centre = mean of R/L ASIS and PSIS"
pelvis: {right_asis: R.ASIS, left_asis: L.ASIS, right_psis: R.PSIS, left_psis: L.PSIS}
hip_centre: {right: R.GTR, left: L.GTR}
right: {knee: R.Knee, ankle: R.Ankle, heel: R.Heel, toe: [R.MT1, R.MT5]}
left: {knee: L.Knee, ankle: L.Ankle, heel: L.Heel, toe: [L.MT1, L.MT5]}
