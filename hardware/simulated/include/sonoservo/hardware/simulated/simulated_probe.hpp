#pragma once
// A simulated probe driver: an Imager behind the ProbeDriver interface. The world knows where the
// probe is, the driver does not: the pose comes from an injected source (in the graph, the
// simulated robot's latest probe_pose; in tests, anything). No usable pose: no frame (NotReady,
// with the source's reason). Each frame carries the pose it was imaged at.
#include <functional>
#include <memory>

#include "sonoservo/hardware/probe_driver.hpp"
#include "sonoservo/hardware/simulated/imager.hpp"

namespace sonoservo::hardware::simulated {

/// The probe's pose now, or why there is none (empty pose, non-empty problem).
struct PoseLookup {
  std::optional<Pose> world_T_probe;
  std::string problem;
};

class SimulatedProbe : public ProbeDriver {
 public:
  using PoseSource = std::function<PoseLookup()>;
  /// ns since the Unix epoch; the default is std::chrono::system_clock (the stamps of DDS samples).
  using Clock = std::function<std::int64_t()>;

  /// Throws std::invalid_argument for a null imager or pose source.
  SimulatedProbe(std::shared_ptr<Imager> imager, PoseSource pose_source, Clock clock = {});

  ImageGeometry geometry() const override { return imager_->geometry(); }
  /// The image at the source's pose, seeded with the frame sequence (0, 1, ... since configure).
  Acquisition acquire() override;
  std::string name() const override { return imager_->name(); }

 protected:
  Status onConfigure() override;

 private:
  std::shared_ptr<Imager> imager_;
  PoseSource pose_source_;
  Clock clock_;
  std::uint64_t next_sequence_ = 0;
};

}  // namespace sonoservo::hardware::simulated
