description: >
  Six features (xg, yg, alpha, sqrt_a, l1, phi2) with the curved-line estimator on the tilted
  asymmetric union, from random starts within +-5 mm per coordinate and up to 10 degrees of the
  target pose (issue #16, 5: one section of an asymmetric object, where the pose-to-features map
  folds). Six features fix all six DOF: a run succeeds only when it ends within 1 mm and 0.01 rad
  of the target pose.
scenario: ../scenarios/union_tilted_lobe_curved_line.yaml
runs: 100
seed: 1
start: {around: target, position: 0.005, rotation: 0.1745}
success: {position: 1.0e-3, rotation: 0.01}
