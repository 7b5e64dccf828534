#pragma once
// `sonoservo play FILE --offline --scenario S --out DIR`: a recording processed frame by frame
// without DDS, by the same pipeline objects the graph runs: each recorded image (with the latched
// /probe/geometry) is segmented (pipeline::ImageSegmenter, the scenario's segmentation), its
// sections' features computed (the scenario's feature set), the model-free normals estimated from
// the recorded probe poses (pipeline::SectionNormals, the scenario's estimator), and s - s* formed
// with the s* of the recorded /servo/target in force at that image. The result is the usual
// trace.csv and figures (components/results), velocities from the recorded /servo/cmd_twist of
// that frame.
//
// Poses: /probe/pose at the image's stamp when recorded, else /robot/probe_pose interpolated
// (pipeline::PoseCache, at most 20 ms apart, never extrapolated). An image without a pose gets
// features but no normals.
// Error policy: a bad scenario or an unreadable file throws (config::ConfigError / runtime_error);
// a bad message is counted and skipped; damage in the file ends the processing there (reported).
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace sonoservo::recording {

struct OfflineOptions {
  std::string input;
  std::string scenario;  ///< segmentation, features, estimator (the servo part; no world needed)
  std::filesystem::path out;
  bool plots = true;
};

struct OfflineReport {
  int images = 0;                            ///< image messages read
  int segmented = 0;                         ///< frames with the scenario's number of sections
  int withNormals = 0;                       ///< frames whose normals the estimator gave (Ok or Degraded)
  int withTarget = 0;                        ///< frames with an s* from a recorded target
  int skipped = 0;                           ///< undecodable or inconsistent messages
  std::int64_t firstStamp = 0;               ///< ns: the stamp of the first frame (trace.csv's time 0)
  std::vector<std::string> problems;         ///< the first few reasons a frame gave nothing
  std::optional<std::string> error;          ///< damage in the file (everything before it was processed)
  std::vector<std::filesystem::path> files;  ///< written
};

OfflineReport processOffline(const OfflineOptions& options);

}  // namespace sonoservo::recording
