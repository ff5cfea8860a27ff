%YAML:1.0
---
format: retrace-features
version: 1
feature_type: sift
parameters: "nfeatures=0 contrast=0.04"
image_sha1: "1680d53373928e13aad1d1eY1fb94dd38697c888"
image_width: 16
image_height: 16
keypoint_count: 2
keypoints: [ 1., 2., 3., -1., 0., 0, -1, 4., 5., 3., 90., 0., 0, -1 ]
descriptors: !!opencv-matrix
   rows: 2
   cols: null
   dt: f
   data: [ 1., 1., 1., 1., 1., 1., 1., 1. ]
