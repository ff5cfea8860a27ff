%YAML:1.0
---
format: retrace-features
version: 1
feature_type: sift
parameters: fuzz
image_sha1: "1680d53373928e13aad1d1e61fb94dd38697c888"
image_width: 16
image_height: 16
keypoint_count: 0
keypoints: []
