%YAML:1.0
---
calibration_time: "Thu Jan  1 00:00:00 2025"
nr_of_frames: 12
image_width: 640
image_height: 480
flags: 0
camera_matrix: !cv-oatrix
   rows: 3
   cols: 3
   dt: d
   data:~[ 530., 0. ]
dioosirttn_coefficients: !!opencv-matri data: [ -0.2, 0.04, 0., 1.0000000000000000e-03, 0. ]
avg_reprojection_error: 1.03
