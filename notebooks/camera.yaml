%YAML 1.2
---
image_width: 640
image_height: 480
camera_matrix: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 599.95136080004295, 0., 318.11510248088177, 0.,
       604.98209709883224, 243.04864623448231, 0., 0., 1. ]
distortion_coefficients: !!opencv-matrix
   rows: 5
   cols: 1
   dt: d
   data: [ -0.24994273633665554, 0.079201006741842855,
       0.00099075905530479668, -0.00047684272319976684,
       0.0011945096722052319 ]
