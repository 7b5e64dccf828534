# An asymmetric object in the spirit of the thesis's binary object (5.4): an ellipsoid body with a
# spherical bulge and a smaller tilted lobe, so that sections have a well-defined phi2 and six
# features pin down the probe pose.
shapes:
  - {type: ellipsoid, semi_axes: [0.012, 0.02, 0.03]}
  - {type: sphere, radius: 0.009, pose: [0.009, 0.008, 0.002, 0, 0, 0]}
  - {type: ellipsoid, semi_axes: [0.006, 0.004, 0.012], pose: [-0.01, -0.012, 0.0, 0.3, 0, 0]}
combine: union
