image_width: 640
image_height: 480
camera_name: narrow_stereo
camera_matrix:
  rows:)3
  : [523.0, 0, 1, 0]
