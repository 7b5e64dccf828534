// Expected figures of every shipped scenario, as docs/results.md states them (its results
// table, "Imaging in the loop"). `sonoservo sim` is deterministic (seeded noise), so the bounds are tight: iteration
// counts within max(3, 1 %) of the measured count, final errors and floors within 1.15x of the measured value where
// docs/results.md quotes it, pose errors at the floating-point floor (1e-12..1e-10 m) within 3x. Measured 2026-12-16
// with `sonoservo sim --no-plots` of the ASan+UBSan tree and checked again with the Release tree (all 22 pass; the
// figures agree to every printed digit).
#include "scenario_expectations.hpp"

#include <algorithm>
#include <ostream>

namespace sonoservo::testing {
namespace {

/// Iterations within max(3, 1 %) of the measured count.
TargetBounds near(int measured, double maxErrorNorm) {
  TargetBounds b;
  const int slack = std::max(3, measured / 100);
  b.minIterations = measured - slack;
  b.maxIterations = measured + slack;
  b.maxFeatureErrorNorm = maxErrorNorm;
  return b;
}

/// A model-based ellipsoid run to 1e-6 (B1-B3): 471 iterations against the ideal 470; the symmetric
/// ellipsoid's pose is not unique, so the reached pose stays millimetres from the capture pose.
TargetBounds ellipsoidModel() {
  TargetBounds b = near(471, 1e-6);
  b.minPositionError = 1e-3;  // measured 2.2 mm, 0.56 rad
  b.maxPositionError = 4e-3;
  b.maxRotationError = 0.7;
  return b;
}

/// B4-B6: 0.3 mm contour noise, run to the 400-frame horizon; the final |s - s*| is the noise floor.
TargetBounds ellipsoidNoise(double measuredFloor) {
  TargetBounds b;
  b.maxIterations = 400;
  b.maxFeatureErrorNorm = 1.15 * measuredFloor;
  return b;
}

/// A six-feature run that recovers the pose to the floating-point floor.
TargetBounds poseRecovered(int iterations, double tolerance, double position, double rotation) {
  TargetBounds b = near(iterations, tolerance);
  b.maxPositionError = 3 * position;
  b.maxRotationError = 3 * rotation;
  return b;
}

TargetBounds withNormals(TargetBounds b, double measuredMeanDeg) {
  b.maxNormalErrorMeanDeg = 1.1 * measuredMeanDeg;
  b.minNormalErrorMeanDeg = 0.9 * measuredMeanDeg;
  return b;
}

/// Peak |v| (m/s) and |w| (rad/s) and the angular jerk RMS within 1.15x of the measured (a speed at
/// the 1 rad/s limit is bounded by the limit).
TargetBounds withMotion(TargetBounds b, std::pair<double, double> peak, double jerk) {
  const double slack = 1 + 1e-9;  // a saturated command equals the limit to rounding
  b.peakLinearSpeed = {peak.first / 1.15, std::min(0.1 * slack, 1.15 * peak.first)};
  b.peakAngularSpeed = {peak.second / 1.15, std::min(1.0 * slack, 1.15 * peak.second)};
  b.angularJerkRms = {jerk / 1.15, 1.15 * jerk};
  return b;
}

/// A run the thesis's tuning does not bring to its tolerance: the horizon reached, |s - s*| within
/// 1.15x of the measured, normals within 10 %, and the motion as measured.
TargetBounds notReached(int horizon, double error, double normalsDeg, std::pair<double, double> peak, double jerk) {
  TargetBounds b = withNormals(near(horizon, 1.15 * error), normalsDeg);
  b.converged = false;
  b.minFeatureErrorNorm = error / 1.15;
  return withMotion(b, peak, jerk);
}

std::vector<ScenarioExpectation> build() {
  std::vector<ScenarioExpectation> all;
  // --- ellipsoid, model normals (B1-B6) ---
  all.push_back({"ellipsoid_model_l1", true, {ellipsoidModel()}, {}, "B1: 471 iterations, 2.2 mm / 0.56 rad"});
  all.push_back({"ellipsoid_model_l1_over_sqrt_a", true, {ellipsoidModel()}, {}, "B2: 471"});
  all.push_back({"ellipsoid_model_phi1", true, {ellipsoidModel()}, {}, "B3: 471"});
  all.push_back({"ellipsoid_model_l1_noise", true, {ellipsoidNoise(2.61e-4)}, {}, "B4: floor 2.61e-4 at 400"});
  all.push_back({"ellipsoid_model_l1_over_sqrt_a_noise", true, {ellipsoidNoise(2.82e-4)}, {}, "B5: floor 2.82e-4"});
  all.push_back({"ellipsoid_model_phi1_noise", true, {ellipsoidNoise(2.94e-4)}, {}, "B6: floor 2.94e-4"});
  // --- ellipsoid, model-free normals ---
  all.push_back({"ellipsoid_curved_line",
                 true,
                 {withMotion(withNormals(near(502, 1e-6), 0.749), {1.247e-2, 0.4117}, 0.03037)},
                 {},
                 "F1: 502 iterations, mean normal error 0.749 deg at the end, |v| to 12 mm/s"});
  {
    // F2: 0.4 mm noise, 600 frames to the horizon; the floor (final |s - s*|) 1.03e-3, and the normals
    // degrade once the probe stops (79 deg mean at the end: no motion, nothing to estimate from).
    TargetBounds b;
    b.maxIterations = 620;
    b.maxFeatureErrorNorm = 1.15 * 1.03e-3;
    b.minNormalErrorMeanDeg = 70;
    all.push_back({"ellipsoid_curved_line_noise", true, {b}, {}, "F2: floor 1.03e-3, normals 79 deg"});
  }
  {
    TargetBounds b = withNormals(near(390, 1e-6), 0.254);
    all.push_back({"ellipsoid_straight_line", true, {b}, {}, "C1: 390, 0.254 deg mean / 0.875 max"});
  }
  all.push_back(
      {"ellipsoid_quadric", true, {withNormals(near(826, 1e-5), 13.02)}, {}, "C10: 826 to 1e-5, 13.0 deg mean"});
  all.push_back(
      {"ellipsoid_kalman", true, {withNormals(near(600, 1e-6), 9.38)}, {}, "Kalman: 600, 9.38 deg mean at the end"});
  all.push_back({"ellipsoid_two_targets_hold",
                 true,
                 {withNormals(near(502, 1e-6), 0.749), withNormals(near(537, 1e-6), 1.283)},
                 {},
                 "502 + 537 with 250 still frames between"});
  // --- the thesis's estimator sweeps and noisy runs on the ellipsoid (issue #16; measured 2026-12-24,
  // Release tree; peak speeds and the angular jerk, the RMS of the frame-to-frame change of w over the
  // servo rows, within 1.15x) ---
  all.push_back({"ellipsoid_curved_line_beta_1",
                 false,
                 {notReached(800, 1.69e-3, 6.41, {0.056, 1.0}, 0.2768)},
                 {},
                 "F3 differs: beta 1 forgets nothing, |e| 1.69e-3 after 800, normals 6.4 deg, w saturated at 1 rad/s"});
  all.push_back({"ellipsoid_curved_line_beta_0_5",
                 true,
                 {withMotion(withNormals(near(476, 1e-6), 0.327), {8.18e-3, 0.4117}, 0.01081)},
                 {},
                 "F4: 476 (F1: 502), the smoothest of the sweep"});
  all.push_back({"ellipsoid_curved_line_beta_0_035",
                 false,
                 {notReached(400, 5.39e-3, 14.48, {8.18e-3, 0.8232}, 0.06073)},
                 {},
                 "F5: degraded, |e| 5.4e-3 at the 400-frame horizon, w to 0.82 rad/s, normals 14.5 deg"});
  all.push_back({"ellipsoid_curved_line_epsilon0_1",
                 true,
                 {withMotion(withNormals(near(464, 1e-6), 0.0303), {4.556e-2, 1.0}, 0.06803)},
                 {},
                 "F6: 464, transients: |v| to 46 mm/s and w to the 1 rad/s limit (F1: 12 mm/s, 0.41 rad/s)"});
  all.push_back({"ellipsoid_curved_line_epsilon0_1e-5",
                 true,
                 {withMotion(withNormals(near(502, 1e-6), 0.749), {1.247e-2, 0.4117}, 0.03037)},
                 {},
                 "F7 differs: identical to F1 (no transient)"});
  all.push_back({"ellipsoid_curved_line_epsilon0_1e-40",
                 true,
                 {withMotion(withNormals(near(502, 1e-6), 0.749), {1.247e-2, 0.4117}, 0.03037)},
                 {},
                 "F8: identical to F1, smooth"});
  {
    TargetBounds b = withMotion(near(173, 1.15 * 7.83e-3), {1.024e-2, 0.4223}, 0.04231);
    b.maxIterations = 400;
    all.push_back({"ellipsoid_straight_line_noise", true, {b}, {}, "C2: below 1e-2 at 173, |e| 7.8e-3 at 400"});
  }
  all.push_back({"ellipsoid_straight_line_beta_1",
                 false,
                 {notReached(1000, 9.27e-3, 14.73, {8.97e-3, 0.4117}, 0.01685)},
                 {},
                 "C4 differs: beta 1, |e| 9.3e-3 after 1000, normals 14.7 deg"});
  all.push_back({"ellipsoid_straight_line_beta_0_5",
                 true,
                 {withMotion(withNormals(near(471, 1e-6), 0.0654), {1.016e-2, 0.4117}, 0.01583)},
                 {},
                 "C5: 471 (C1: 390), slower"});
  {
    // C6 differs: the thesis diverges; here |e| 7.6e-6 at the 400-frame horizon, short of 1e-6.
    TargetBounds b = notReached(400, 7.6e-6, 0.167, {9.26e-3, 0.4117}, 0.01431);
    all.push_back({"ellipsoid_straight_line_beta_0_035", false, {b}, {}, "C6 differs: no divergence"});
  }
  all.push_back({"ellipsoid_straight_line_epsilon0_1e-40",
                 true,
                 {withMotion(withNormals(near(390, 1e-6), 0.254), {2.025e-2, 0.4117}, 0.03247)},
                 {},
                 "C7: identical to C1"});
  all.push_back({"ellipsoid_straight_line_epsilon0_1e-7",
                 true,
                 {withMotion(withNormals(near(390, 1e-6), 0.254), {2.025e-2, 0.4117}, 0.03247)},
                 {},
                 "C8 differs: identical to C1 (no transient)"});
  {
    TargetBounds b = withMotion(near(266, 1.15 * 8.76e-4), {1.384e-2, 1.0}, 0.0785);
    b.maxIterations = 400;
    all.push_back({"ellipsoid_quadric_noise", true, {b}, {}, "C11: w to the limit, jerk 0.079 (C2: 0.042)"});
  }
  // --- in contact, vy under force control (METHOD 10.4) ---
  {
    TargetBounds b = near(288, 1e-5);
    b.forceMean = {1.99, 2.01};          // measured 1.9998 N
    b.maxForceRmsError = 1.15 * 0.0508;  // measured 0.0508 N: the sensor's 0.05 N of noise
    b.maxForce = 1.15 * 2.180;           // measured 2.180 N
    all.push_back(
        {"ellipsoid_contact_force", true, {b}, {}, "288 to 1e-5, force 2.000 N, RMS error 0.0508 N, max 2.18 N"});
  }
  {
    // X2 on the B-mode egg volume, run to the 940-frame horizons: final |s - s*| 8.48e-4 and 2.00e-3.
    TargetBounds first = near(36, 1.15 * 8.48e-4), second = near(3, 1.15 * 2.00e-3);
    for (TargetBounds* b : {&first, &second}) {
      b->forceMean = {1.99, 2.01};          // measured 2.0001 / 2.0003 N
      b->maxForceRmsError = 1.15 * 0.0507;  // measured 0.0504 / 0.0507 N
      b->maxForce = 1.15 * 2.231;           // measured 2.231 / 2.231 N
    }
    all.push_back({"egg_contact_x2_two_targets",
                   true,
                   {first, second},
                   {},
                   "36 + 3 to 2e-2 (floors 8.5e-4, 2.0e-3 at the horizons), 2 N held, RMS error 0.050 / 0.051 N"});
  }
  {
    // X4 on binary images in contact, run to the 3000-frame horizon: first below 0.1 at 1661, final |s - s*|
    // 0.0306 (phi2's pixel noise), pose 2.03e-5 m / 2.06e-3 rad, mean normal error 4.21 deg.
    TargetBounds b = withNormals(near(1661, 1.15 * 0.0306), 4.21);
    b.maxPositionError = 1.15 * 2.03e-5;
    b.maxRotationError = 1.15 * 2.06e-3;
    b.forceMean = {1.99, 2.01};          // measured 1.9998 N
    b.maxForceRmsError = 1.15 * 0.0504;  // measured 0.0504 N
    b.maxForce = 1.15 * 2.211;           // measured 2.211 N
    all.push_back({"pear_contact_x4", true, {b}, {}, "X4: 1661 to 0.1, pose 2.0e-5 m / 2.1e-3 rad, 2 N held"});
  }
  {
    // The demo: B1 on B-mode images in contact (the snake in the loop), to 1e-3.
    TargetBounds b = near(46, 1e-3);
    b.forceMean = {1.985, 2.0};          // measured 1.9917 N (the probe moves: damping)
    b.maxForceRmsError = 1.15 * 0.0534;  // measured 0.0534 N
    b.maxForce = 1.15 * 2.157;           // measured 2.157 N
    all.push_back({"ellipsoid_contact_bmode", true, {b}, {}, "46 to 1e-3 on B-mode in contact, 2 N, RMS 0.053 N"});
  }
  {
    // Breathing (moving object), periodic feed-forward: first within 1e-3 at 226, final 3.74e-6, tracking RMS
    // 1.84e-4 over 524 frames (without compensation 2.71e-3: tests/servo/test_moving_object.cpp).
    TargetBounds b = near(226, 1.15 * 3.74e-6);
    b.maxTrackingErrorRms = 1.15 * 1.84e-4;
    all.push_back({"ellipsoid_breathing", true, {b}, {}, "226 to 1e-3, tracking RMS 1.8e-4 (periodic feed-forward)"});
  }
  // --- six features on unions (pose recovered) ---
  all.push_back({"union_model_6features",
                 true,
                 {poseRecovered(741, 1e-9, 1.1e-12, 2.8e-11), poseRecovered(796, 1e-9, 6.0e-13, 5.2e-11)},
                 {},
                 "741 / 796 to 1e-9, pose 1.1e-12 m / 2.8e-11 rad and 6.0e-13 m / 5.2e-11 rad"});
  all.push_back({"union_curved_line_6features",
                 true,
                 {poseRecovered(2451, 1e-9, 1.07e-11, 2.16e-10), poseRecovered(2496, 1e-9, 7.28e-12, 9.82e-11)},
                 {},
                 "V1: 2451 + 2496, 1.07e-11 m / 2.16e-10 rad and 7.28e-12 m / 9.82e-11 rad"});
  all.push_back({"union_straight_line_6features",
                 true,
                 {poseRecovered(2498, 1e-9, 7.6e-12, 1.9e-10), poseRecovered(2507, 1e-9, 6.5e-12, 9.2e-11)},
                 {},
                 "V2: 2498 + 2507, 7.6e-12 m / 1.9e-10 rad and 6.5e-12 m / 9.2e-11 rad"});
  // Regression runs on other asymmetric unions (one target, gain 0.5).
  all.push_back({"union_tilted_lobe_curved_line",
                 true,
                 {withNormals(poseRecovered(1168, 1e-10, 2.32e-13, 6.14e-12), 0.419)},
                 {},
                 "1168, 2.3e-13 m / 6.1e-12 rad"});
  all.push_back({"union_tilted_lobe_straight_line",
                 true,
                 {withNormals(poseRecovered(1222, 1e-10, 1.37e-13, 5.22e-12), 0.423)},
                 {},
                 "1222, 1.4e-13 m / 5.2e-12 rad"});
  all.push_back({"union_two_lobes_curved_line",
                 true,
                 {withNormals(poseRecovered(1551, 1e-9, 1.95e-12, 1.13e-10), 3.48)},
                 {},
                 "1551, 1.9e-12 m / 1.1e-10 rad, 3.5 deg mean normal error at the end"});
  {
    // X5: two sections on B-mode images, 10 features, straight line, in contact, the tray moved from 20 s to
    // 44 s, no compensation: first below 2e-2 at 32, |e| 7.79e-3 at the 1500-frame horizon, tracking RMS
    // |s - s*| 0.0757 (alpha's noise and the lag), force 2.001 N, RMS error 0.0504 N, max 2.234 N.
    TargetBounds b = near(32, 1.15 * 7.79e-3);
    b.maxTrackingErrorRms = 1.15 * 0.0757;
    b.forceMean = {1.99, 2.01};
    b.maxForceRmsError = 1.15 * 0.0504;
    b.maxForce = 1.15 * 2.234;
    all.push_back({"two_sections_x5_tray", true, {b}, {}, "X5: tracks the moved tray with lag, 2 N held"});
  }
  // --- six features, the quadric and the small displacement (V3-V5, thesis C.3) ---
  {
    // V3: target 1 not reached after 3500 frames (|e| 2.17e-2, phi2's error), pose 5.2e-5 m / 1.8e-4 rad;
    // the run ends there (the second target is not attempted).
    TargetBounds b = notReached(3500, 2.17e-2, 5.45, {7.24e-4, 1.944e-2}, 1.12e-4);
    all.push_back({"union_quadric_6features", false, {b}, {}, "V3: not reached, no divergence"});
  }
  {
    // V4 differs: the quadric stalls (no progress) at |e| 1.37 after 914 frames, pose 3.2 mm / 0.031 rad.
    TargetBounds b = notReached(914, 1.37, 15.92, {5.90e-4, 6.78e-3}, 1.025e-4);
    b.minPositionError = 2.5e-3;
    all.push_back({"union_quadric_small_offset", false, {b}, {}, "V4 differs: stalls"});
  }
  all.push_back(
      {"union_straight_line_small_offset",
       true,
       {withMotion(withNormals(poseRecovered(1377, 1e-5, 4.39e-8, 5.26e-7), 0.424), {5.84e-4, 4.19e-3}, 1.044e-5)},
       {},
       "V5: 1377 to 1e-5, pose 4.4e-8 m / 5.3e-7 rad, smooth"});
  all.push_back(
      {"union_curved_line_small_offset",
       true,
       {withMotion(withNormals(poseRecovered(1377, 1e-5, 4.31e-8, 4.64e-7), 0.381), {5.71e-4, 4.56e-3}, 1.298e-5)},
       {},
       "V5: 1377 to 1e-5, pose 4.3e-8 m / 4.6e-7 rad, smooth"});
  // --- experiments X1, X3 in simulation, U3 ---
  {
    // X1: B-mode ball, S3, gain 0.1, the update gate: 823 frames to 2e-4, then to the 2000-frame horizon;
    // final |e| 7.65e-6; floors over the last 200 rows xg 6.0e-6, yg 4.0e-6, sqrt_a 4.6e-6 m.
    TargetBounds b = withMotion(near(823, 1.15 * 7.65e-6), {1.064e-3, 4.544e-5}, 1.662e-6);
    b.floorRows = 200;
    b.floors = {{"xg", 1.15 * 6.03e-6}, {"yg", 1.15 * 4.04e-6}, {"sqrt_a", 1.15 * 4.63e-6}};
    all.push_back({"ball_x1", true, {b}, {}, "X1: 823 to 2e-4, floors 4-6 um"});
  }
  {
    // X3: B-mode bean, S5a, straight line, gain 0.3: 96 + 180 frames to 2e-2, 1250 each to the horizon.
    TargetBounds t1 = withMotion(near(96, 1.15 * 6.15e-3), {2.083e-2, 0.5269}, 0.05428);
    TargetBounds t2 = withMotion(near(180, 1.15 * 1.12e-3), {2.923e-2, 0.7421}, 0.04574);
    t1.floorRows = t2.floorRows = 200;
    t1.floors = {{"xg", 1.15 * 4.31e-5},
                 {"yg", 1.15 * 1.82e-4},
                 {"alpha", 1.15 * 6.5e-3},
                 {"sqrt_a", 1.15 * 3.13e-4},
                 {"l1", 1.15 * 5.12e-4}};
    t2.floors = {{"xg", 1.15 * 3.91e-5},
                 {"yg", 1.15 * 8.37e-5},
                 {"alpha", 1.15 * 3.97e-3},
                 {"sqrt_a", 1.15 * 3.09e-4},
                 {"l1", 1.15 * 8.78e-5}};
    all.push_back({"kidney_x3_two_targets", true, {t1, t2}, {}, "X3: both targets reached"});
  }
  {
    // U3: the quadric on the B-mode egg: target 1 below 2e-2 at 187 then off again (|e| 9.3e-3 at its
    // horizon), target 2 not reached (2.42e-2 at 940); w at the 1 rad/s limit, angular jerk 0.70 / 0.33
    // rad/s per frame (U2: 0.080 / 0.121).
    TargetBounds t1 = withMotion(near(187, 1.15 * 9.31e-3), {3.0e-2, 1.0}, 0.7034);
    TargetBounds t2 = withMotion(near(940, 1.15 * 2.42e-2), {2.546e-2, 1.0}, 0.3308);
    t2.converged = false;
    t2.minFeatureErrorNorm = 2.42e-2 / 1.15;
    all.push_back({"egg_quadric_two_targets", false, {t1, t2}, {}, "U3: unsatisfactory, as the thesis"});
  }
  // --- images in the loop ---
  {
    // B-mode + snake, s* segmented from the target image (image below the face, 80 mm deep): 201
    // frames to 2e-3, then to the 500-frame horizon; |e| 1.21e-3 there (alpha's segmentation noise);
    // centroid 10.5 mm at the start, 46 um from s* at the end (one frame: bound 2x).
    TargetBounds b = near(201, 1.15 * 1.21e-3);
    b.maxCentroidError = 2 * 4.58e-5;
    all.push_back({"ellipsoid_model_l1_bmode",
                   true,
                   {b},
                   std::pair{10.0e-3, 11.2e-3},
                   "201 to 2e-3, |e| 1.21e-3 at 500, centroid 10.5 mm -> 46 um"});
  }
  {
    // U1: B-mode volume + snake, curved line, 940 servo frames per target to the horizon. Floors: RMS
    // of the last 200 trace rows of each target (target 1's include its 100 still frames).
    TargetBounds t1 = near(44, 2e-2), t2 = near(16, 2e-2);
    t1.floorRows = t2.floorRows = 200;
    t1.floors = {{"xg", 1.15 * 1.29e-5},
                 {"yg", 1.15 * 9.52e-6},
                 {"alpha", 1.15 * 2.55e-3},
                 {"sqrt_a", 1.15 * 1.19e-5},
                 {"l1", 1.15 * 1.96e-5}};
    t2.floors = {{"xg", 1.15 * 3.91e-5},
                 {"yg", 1.15 * 2.17e-5},
                 {"alpha", 1.15 * 9.61e-3},
                 {"sqrt_a", 1.15 * 3.11e-5},
                 {"l1", 1.15 * 2.09e-5}};
    all.push_back({"egg_curved_line_two_targets", true, {t1, t2}, {}, "U1: floors as in docs/results.md"});
  }
  {
    // U2: straight line, noisier than U1 (target 2's alpha floor 1.7e-2 rad, its final |e| 1.8e-2
    // just below the 2e-2 tolerance).
    TargetBounds t1 = near(62, 2e-2), t2 = near(3, 2e-2);
    t1.floorRows = t2.floorRows = 200;
    t1.floors = {{"xg", 1.15 * 1.44e-5},
                 {"yg", 1.15 * 4.94e-5},
                 {"alpha", 1.15 * 4.11e-3},
                 {"sqrt_a", 1.15 * 6.8e-5},
                 {"l1", 1.15 * 1.06e-4}};
    t2.floors = {{"xg", 1.15 * 1.04e-4},
                 {"yg", 1.15 * 3.77e-5},
                 {"alpha", 1.15 * 1.71e-2},
                 {"sqrt_a", 1.15 * 7.4e-5},
                 {"l1", 1.15 * 1.6e-4}};
    t1.angularJerkRms = {0.07951 / 1.15, 1.15 * 0.07951};  // U3's comparison (docs/results.md)
    t2.angularJerkRms = {0.1208 / 1.15, 1.15 * 0.1208};
    all.push_back({"egg_straight_line_two_targets", true, {t1, t2}, {}, "U2: floors as in docs/results.md"});
  }
  {
    // V1 on binary images, 3500 servo frames per target to the horizon: the pose is recovered to the
    // pixel grid's floor: measured 2.52e-4 m / 6.96e-4 rad and 2.22e-5 m / 1.97e-3 rad, 620 + 904
    // frames to 5e-2 (as in docs/results.md; the image below the face, 2026-12-22); bounds 1.5x (pixel
    // quantisation: a small change of the path can move the reached pose by a fraction of a pixel).
    // ASan: 334 s CPU, the longest scenario.
    TargetBounds t1 = near(620, 5e-2), t2 = near(904, 5e-2);
    t1.maxPositionError = 1.5 * 2.52e-4;
    t1.maxRotationError = 1.5 * 6.96e-4;
    t2.maxPositionError = 1.5 * 2.22e-5;
    t2.maxRotationError = 1.5 * 1.97e-3;
    all.push_back({"binary_curved_line_6features", true, {t1, t2}, {}, "V1 on binary images"});
  }
  return all;
}

}  // namespace

void PrintTo(const ScenarioExpectation& e, std::ostream* os) { *os << e.name; }

const std::vector<ScenarioExpectation>& shippedScenarioExpectations() {
  static const std::vector<ScenarioExpectation> all = build();
  return all;
}

}  // namespace sonoservo::testing
