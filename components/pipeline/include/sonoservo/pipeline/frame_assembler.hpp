#pragma once
// Gathers the sections of one frame, which arrive one message per section id (the graph's
// estimation/normals), into the ServoFrame the state machine takes. A frame is complete when
// sections 0..count-1 are in; a section of a newer frame before that closes the old one as
// incomplete (a bad frame for the servo, not silently dropped). Ids >= count are not servoed on.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <variant>

#include "sonoservo/pipeline/servo_state_machine.hpp"

namespace sonoservo::pipeline {

struct IncompleteFrame {
  std::uint64_t sequence = 0;
  std::string reason;
};

class FrameAssembler {
 public:
  /// Throws std::invalid_argument when sections < 1.
  explicit FrameAssembler(int sections);

  /// What adding one section gave: nothing yet, a complete frame, or a frame closed incomplete
  /// (then this section starts the next frame). `stamp_ns` of a frame is its first section's.
  struct Output {
    std::optional<IncompleteFrame> incomplete;
    std::optional<ServoFrame> complete;
    std::int64_t stamp_ns = 0;  ///< of the frame `incomplete` or `complete` refers to
  };
  Output add(std::uint64_t sequence, std::uint32_t section_id, std::int64_t stamp_ns, Contour section, bool warming_up);
  /// Drops the frame being gathered (e.g. after a malformed section of it).
  void reset();

 private:
  int sections_;
  std::map<std::uint32_t, Contour> pending_;
  std::uint64_t sequence_ = 0;
  std::int64_t stamp_ns_ = 0;
  bool warming_up_ = false;
};

}  // namespace sonoservo::pipeline
