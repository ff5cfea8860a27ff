<?xml version="1.0"?>
<opencv_storage>
<image_width>64</image_width>
<image_height>48</image_height>
<camera_matrix type_id="opencv-matrix"><rows>3</rows><cols>3</cols><dt>d</dt>
  <data>55.4 0. 31.5 0. 56.1 23.5 0. 0. 1.</data></camera_matrix>
<distortion_coefficients type_id="opencv-matrix"><rows>1</rows><cols>8</cols><dt>d</dt>
  <data>-0.1 0.01 0. 0. 0. 0.2 0.01 0.</data></distortion_coefficients>
</opencv_storage>
