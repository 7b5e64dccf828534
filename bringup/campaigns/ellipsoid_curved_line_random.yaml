description: >
  Five features (xg, yg, alpha, sqrt_a, l1) with the curved-line estimator on the ellipsoid, from
  random starts within +-1 cm per coordinate and up to 15 degrees of the target pose (issue #16:
  the success rate from starts nobody picked). Five features fix 5 of the 6 DOF: a run succeeds when
  the features reach the target.
scenario: ../scenarios/ellipsoid_curved_line.yaml
runs: 100
seed: 1
start: {around: target, position: 0.01, rotation: 0.2618}
