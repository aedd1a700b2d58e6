<?xml version="1.0"?>
<opencv_storage>
<calibration_time>"Thu Jan  1 00:00:00 2025"</calibration_time>
<nr_of_frames>12</nr_of_frames>
<image_width>640</image_width>
<image_height>480</image_height>
<flags>0</flags>
<camera_matrix type_id="opencv-matrix">
  <rows>3</rows>
  <cols>3</cols>
  <dt>d</dt>
  <data>
    530. 0. 320.5 0. 531. 239.5 0. 0. 1.</data></camera_matrix>
<distortion_coefficients type_id="opencv-matrix">
  <rows>5</rows>
  <cols>1</cols>
  <dt>d</dt>
  <data>
    -0.2 0.04 0. 1.0000000000000000e-03 0.</data></distortion_coefficients>
<avg_reprojection_error>0.31</avg_reprojection_error>
</opencv_storage>
