# An asymmetric object for the six-feature runs of thesis 5.4 / C.3: an organ-sized ellipsoid body
# tilted about X and Y, with one smaller tilted lobe bulging out of its side. None of the body's
# symmetry planes is near the image plane, and the lobe is off the plane: an object that is
# (nearly) mirror-symmetric about a plane close to the image plane shows the same section at the
# mirrored pose, so six moment features cannot tell the two poses apart.
shapes:
  - {type: ellipsoid, semi_axes: [0.0136, 0.0204, 0.0326], pose: [0, 0, 0, -0.266, -0.228, 0]}
  - {type: ellipsoid, semi_axes: [0.0046, 0.0056, 0.0112], pose: [0.0049, 0.0132, 0.0046, 0.215, -0.168, -0.568]}
combine: union
