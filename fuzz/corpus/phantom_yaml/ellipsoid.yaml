# The ellipsoid of the thesis simulations (5.2, C.1): semi-axes 1, 2.5, 4 cm, in metres.
shapes:
  - {type: ellipsoid, semi_axes: [0.01, 0.025, 0.04], pose: [0, 0, 0, 0, 0, 0]}
