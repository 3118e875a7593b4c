# BMClab/BMC Cortex TRC trials (walk.trc, walk1.trc, walk2.trc): the Fukuchi set plus
# medial knee and ankle markers, so the knee and ankle are the epicondyle and malleolus
# midpoints (joint centres) instead of the lateral markers.
description: "hip = GTR, knee = midpoint of Knee and Knee.Medial, ankle = midpoint of Ankle and Ankle.Medial, heel = Heel, toe = midpoint of MT1 and MT5; pelvis = PSIS midpoint -> ASIS midpoint"
pelvis: {right_asis: R.ASIS, left_asis: L.ASIS, right_psis: R.PSIS, left_psis: L.PSIS}
hip_centre: {right: R.GTR, left: L.GTR}
right: {knee: [R.Knee, R.Knee.Medial], ankle: [R.Ankle, R.Ankle.Medial], heel: R.Heel, toe: [R.MT1, R.MT5]}
left: {knee: [L.Knee, L.Knee.Medial], ankle: [L.Ankle, L.Ankle.Medial], heel: L.Heel, toe: [L.MT1, L.MT5]}
