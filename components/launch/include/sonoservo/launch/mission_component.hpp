#pragma once
// The `mission` component the launcher runs in its own container: publishes the targets on
// servo/target in sequence and records servo/features, servo/status, servo/cmd_twist and
// robot/probe_pose into a MissionRecorder. Parameters `scenario` (file) and `capture` (graph |
// scenario) are declared at construction; the scenario is loaded and the targets' s* captured in
// onConfigure. Thread-safe accessors for the launcher's main thread.
#include <sonoservo/runtime/component.hpp>

#include <memory>
#include <mutex>

#include "sonoservo/launch/mission_recorder.hpp"

namespace sonoservo::launch {

class MissionComponent : public runtime::Component {
 public:
  explicit MissionComponent(const runtime::ComponentOptions& options);
  ~MissionComponent() override;

  MissionAction outcome() const;  ///< None while running
  void abort(const std::string& reason);
  results::RunResult result() const;  ///< throws std::logic_error before configure
  bool robotAtRest(double window) const;
  std::string lastStatus() const;

 protected:
  void onConfigure() override;
  void onCleanup() override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace sonoservo::launch
