#include "sonoservo/core/force_loop.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace sonoservo {
inline namespace core {
namespace {

std::string newtons(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g N", value);
  return text;
}

}  // namespace

void ForceLoopParameters::validate() const {
  auto positive = [](double value, const char* name) {
    if (!(std::isfinite(value) && value > 0))
      throw std::invalid_argument(std::string("force.") + name + ": must be > 0");
  };
  if (axis < 0 || axis > 2) throw std::invalid_argument("force.axis: must be x, y or z (a translation)");
  positive(desired, "desired");
  positive(gain, "gain");
  positive(max, "max");
  positive(max_speed, "max_speed");
  positive(approach_speed, "approach_speed");
  positive(approach_distance, "approach_distance");
  positive(retract_speed, "retract_speed");
  if (!(std::isfinite(contact_lost_below) && contact_lost_below >= 0))
    throw std::invalid_argument("force.contact_lost_below: must be >= 0");
  if (!(max > desired)) throw std::invalid_argument("force.max: must be above force.desired");
  if (!(contact_lost_below < desired)) throw std::invalid_argument("force.contact_lost_below: must be below desired");
  if (!(priority_above > 0) || !(priority_below > 0) || std::isnan(priority_above) || std::isnan(priority_below))
    throw std::invalid_argument("force.priority: thresholds must be > 0");
  if (!(priority_below <= priority_above))
    throw std::invalid_argument("force.priority: below must not exceed above (hysteresis)");
}

std::string_view toString(ForcePhase phase) {
  switch (phase) {
    case ForcePhase::Approach: return "approach";
    case ForcePhase::Track: return "track";
    case ForcePhase::Retract: return "retract";
    case ForcePhase::Rest: return "rest";
  }
  return "rest";
}

ForceLoop::ForceLoop(const ForceLoopParameters& parameters) : parameters_(parameters) { parameters_.validate(); }

void ForceLoop::stop() { phase_ = ForcePhase::Rest; }

void ForceLoop::fail(ForcePhase next, std::string reason) {
  phase_ = next;
  if (fault_.empty()) fault_ = std::move(reason);
}

ForceStep ForceLoop::step(const Twist& vision, const Vector6d& reading, bool saturated, double period) {
  const ForceLoopParameters& p = parameters_;
  ForceStep out;
  out.force = pressingForce(reading);
  if (!std::isfinite(out.force) || !vision.allFinite() || !(period > 0)) {
    fail(ForcePhase::Rest, !std::isfinite(out.force) ? "force reading is not finite" : "bad vision twist or period");
    out.phase = phase_;
    return out;
  }
  if ((phase_ == ForcePhase::Approach || phase_ == ForcePhase::Track) && (saturated || out.force > p.max))
    fail(ForcePhase::Retract, saturated
                                  ? "force sensor saturated (" + newtons(out.force) + "): retracting"
                                  : "force " + newtons(out.force) + " above max " + newtons(p.max) + ": retracting");
  if (phase_ == ForcePhase::Approach && out.force >= p.desired) phase_ = ForcePhase::Track;
  if (phase_ == ForcePhase::Track && out.force < p.contact_lost_below)
    fail(ForcePhase::Rest, "contact lost (force " + newtons(out.force) + " < " + newtons(p.contact_lost_below) + ")");
  if (phase_ == ForcePhase::Retract && out.force < p.contact_lost_below) phase_ = ForcePhase::Rest;  // released
  switch (phase_) {
    case ForcePhase::Approach:
      out.twist[p.axis] = p.approach_speed;
      approached_ += p.approach_speed * period;
      if (approached_ > p.approach_distance) {
        fail(ForcePhase::Rest,
             "no contact force after " + std::to_string(p.approach_distance * 1e3) + " mm of approach");
        out.twist = Twist::Zero();
      }
      break;
    case ForcePhase::Track: out = track(vision, out.force); break;
    case ForcePhase::Retract: out.twist[p.axis] = -p.retract_speed; break;
    case ForcePhase::Rest: break;
  }
  out.phase = phase_;
  return out;
}

ForceStep ForceLoop::track(const Twist& vision, double force) {
  const ForceLoopParameters& p = parameters_;
  const double error = p.desired - force;
  if (std::abs(error) > p.priority_above) paused_ = true;
  if (std::abs(error) < p.priority_below) paused_ = false;
  ForceStep out;
  out.force = force;
  out.vision_paused = paused_;
  out.twist = paused_ ? Twist::Zero() : vision;
  out.twist[p.axis] = std::clamp(p.gain * error, -p.max_speed, p.max_speed);
  return out;
}

}  // namespace core
}  // namespace sonoservo
