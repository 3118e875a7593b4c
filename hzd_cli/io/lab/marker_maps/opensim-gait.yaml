# The marker set of OpenSim's gait examples (gait2354/gait2392, subject01_walk1.trc
# and subject01_static.trc): pelvis R.ASIS, L.ASIS and V.Sacral, three-marker thigh
# and shank clusters in the walking trial, the lateral and medial knee and ankle
# markers only in the static trial (use with --static), heel R.Heel and toe R.Toe.Tip.
description: "OpenSim gait examples: hip = Harrington 2007 from R.ASIS/L.ASIS/V.Sacral, knee = Knee.Lat/Knee.Med midpoint, ankle = Ankle.Lat/Ankle.Med midpoint (static trial, rebuilt in the walk from Thigh/Shank clusters), heel = Heel, toe = Toe.Tip; pelvis = V.Sacral -> ASIS midpoint"
pelvis: {right_asis: R.ASIS, left_asis: L.ASIS, sacrum: V.Sacral}
hip_centre: harrington
right:
  knee: [R.Knee.Lat, R.Knee.Med]
  ankle: [R.Ankle.Lat, R.Ankle.Med]
  heel: R.Heel
  toe: R.Toe.Tip
  thigh_cluster: [R.Thigh.Upper, R.Thigh.Front, R.Thigh.Rear]
  shank_cluster: [R.Shank.Upper, R.Shank.Front, R.Shank.Rear]
left:
  knee: [L.Knee.Lat, L.Knee.Med]
  ankle: [L.Ankle.Lat, L.Ankle.Med]
  heel: L.Heel
  toe: L.Toe.Tip
  thigh_cluster: [L.Thigh.Upper, L.Thigh.Front, L.Thigh.Rear]
  shank_cluster: [L.Shank.Upper, L.Shank.Front, L.Shank.Rear]
