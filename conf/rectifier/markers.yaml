# The phone lies in the holder plate with the four ArUco markers (periguru.rig.phone_case); the
# markers give the screen's homography. E.g. rectifier.light=flat_field rectifier.min_markers=4
defaults:
  - /schema/rectifier/markers@_here_
