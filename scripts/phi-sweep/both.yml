%YAML:1.0
---
image_width: 320
image_height: 240
camera_matrix: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 265.23503108048965, 0., 159.5, 0., 279.98097695458205, 119.5, 0., 0., 1. ]
distortion_coefficients: !!opencv-matrix
   rows: 1
   cols: 5
   dt: d
   data: [ -0.15, 0., 0., 0., 0. ]
camera_pitch_deg: 10
camera_roll_deg: 3
