%YAML:1.0
---
format: retrace-features
version: 1
feature_type: sift
parameters: fuzz
image_sha1: "1680d53373928e13aad1d1e61fb94dd38697c888"
image_width: 16
image_height: 16
keypoint_count: 3
keypoints: [ 1., 2., 3., -1., 0., 0, -1, 4., 5., 3., 90., 0., 0, -1 ]
descriptors: !!opencv-matrix
   rows: 2
   cols: 4
   dt: f
   data: [ 1., 1., 1., 1., 1., 1., 1., 1. ]
