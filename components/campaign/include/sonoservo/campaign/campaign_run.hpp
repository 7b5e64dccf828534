#pragma once
// Running a campaign: each run's start (and noise) drawn from its own seed, so run k is the same
// run whoever computes it and in whatever order; runs spread over threads; every finished run
// appended to DIR/runs.csv at once, so an interrupted campaign resumes where it stopped; then the
// summary (success rate with its Wilson 95 % interval) and the success-against-offset figure.
//
// A run succeeds when every target is reached (|s - s*| below tolerance) and, where the features
// fix all six DOF (rank of L = 6), the end pose is within `success` of the target's pose; with
// fewer DOF fixed only the features are judged (`pose_checked` false in the table).
#include <sonoservo/campaign/campaign_spec.hpp>

#include <atomic>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "sonoservo/core/pose.hpp"

namespace sonoservo::campaign {

struct RunOutcome {
  int index = 0;
  std::uint64_t seed = 0;
  double offsetPosition = 0;  ///< m, |start - reference| translation
  double offsetRotation = 0;  ///< rad, angle of the start's rotation offset
  double contourStd = 0;      ///< m
  bool success = false;
  bool converged = false;    ///< every target reached in feature space
  bool poseChecked = false;  ///< the features fix 6 DOF at the end
  int iterations = 0;        ///< servo frames, all targets
  double featureError = 0;   ///< |s - s*| at the end of the last target
  double positionError = 0;  ///< m, end pose against the last target's
  double rotationError = 0;  ///< rad
  std::string fault;         ///< why it failed (empty on success)
};

/// The start pose of run `index`: reference * the drawn offset (world-frame translation, rotation
/// about the reference's origin). Same (spec, index) -> same pose.
struct DrawnStart {
  Pose pose;
  double offsetPosition = 0, offsetRotation = 0, contourStd = 0;
  std::uint64_t seed = 0;
};
DrawnStart drawStart(const CampaignSpec& spec, const Pose& reference, int index);

struct CampaignSummary {
  int runs = 0, successes = 0, converged = 0;
  double rate = 0, low = 0, high = 0;  ///< success rate and its Wilson 95 % interval
};
/// Wilson score interval at z = 1.96 (the interval stays in [0, 1] and is right at 0 and n).
CampaignSummary summarize(const std::vector<RunOutcome>& runs);

struct CampaignOptions {
  std::filesystem::path out;
  int jobs = 1;         ///< threads
  bool resume = false;  ///< keep the runs already in out/runs.csv
  bool plots = true;
};

/// Runs what is missing, writes runs.csv, summary.json and success_vs_offset.png; returns every
/// run (read back and new). `progress(done, total)` is called after each run; `stop` ends the
/// campaign after the runs in progress (they are kept). Throws config::ConfigError for a bad
/// scenario or a runs.csv from another campaign.
std::vector<RunOutcome> runCampaign(const CampaignSpec& spec, const CampaignOptions& options,
                                    const std::function<void(int, int)>& progress, const std::atomic<bool>& stop);

}  // namespace sonoservo::campaign
