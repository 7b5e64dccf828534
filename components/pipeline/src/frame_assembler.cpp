#include "sonoservo/pipeline/frame_assembler.hpp"

#include <stdexcept>

namespace sonoservo::pipeline {

FrameAssembler::FrameAssembler(int sections) : sections_(sections) {
  if (sections_ < 1) throw std::invalid_argument("frame assembler: sections must be >= 1");
}

void FrameAssembler::reset() {
  pending_.clear();
  warming_up_ = false;
}

FrameAssembler::Output FrameAssembler::add(std::uint64_t sequence, std::uint32_t section_id, std::int64_t stamp_ns,
                                           Contour section, bool warming_up) {
  Output out;
  if (section_id >= static_cast<std::uint32_t>(sections_)) return out;  // not servoed on
  if (!pending_.empty() && sequence != sequence_) {
    out.incomplete = IncompleteFrame{sequence_, "frame " + std::to_string(sequence_) +
                                                    " incomplete: " + std::to_string(pending_.size()) + " of " +
                                                    std::to_string(sections_) + " sections"};
    out.stamp_ns = stamp_ns_;
    reset();
  }
  if (pending_.empty()) {
    sequence_ = sequence;
    stamp_ns_ = stamp_ns;
  }
  pending_[section_id] = std::move(section);
  warming_up_ = warming_up_ || warming_up;
  if (static_cast<int>(pending_.size()) < sections_) return out;
  ServoFrame frame;
  frame.sequence = sequence_;
  frame.normals_warming_up = warming_up_;
  for (auto& [id, contour] : pending_) frame.sections.push_back(std::move(contour));
  if (!out.incomplete) out.stamp_ns = stamp_ns_;
  out.complete = std::move(frame);
  reset();
  return out;
}

}  // namespace sonoservo::pipeline
