#include <sonoservo/runtime/qos.hpp>

#include <cmath>
#include <stdexcept>

namespace sonoservo::runtime {

namespace {
void requirePositive(const std::optional<Nanoseconds>& duration, const char* field) {
  if (duration && duration->count() <= 0)
    throw std::invalid_argument(std::string("QoS ") + field + " must be positive, got " +
                                std::to_string(duration->count()) + " ns");
}
}  // namespace

void QosProfile::validate() const {
  if (depth < 1) throw std::invalid_argument("QoS depth must be >= 1, got " + std::to_string(depth));
  requirePositive(deadline, "deadline");
  requirePositive(lifespan, "lifespan");
  requirePositive(livelinessLease, "livelinessLease");
}

namespace qos {

QosProfile image(Nanoseconds deadline) {
  QosProfile profile;
  profile.reliability = QosProfile::Reliability::BestEffort;  // a late frame is worthless: never repair
  profile.depth = 1;
  profile.deadline = deadline;
  return profile;
}

QosProfile latched() {
  QosProfile profile;
  profile.durability = QosProfile::Durability::TransientLocal;  // late joiners get the last value
  return profile;
}

QosProfile stream() {
  QosProfile profile;
  profile.depth = 5;
  return profile;
}

QosProfile command(double rateHz) {
  if (!(rateHz > 0.0) || !std::isfinite(rateHz))
    throw std::invalid_argument("command QoS rate must be a positive finite number of Hz");
  const auto period = Nanoseconds(static_cast<std::int64_t>(std::llround(1e9 / rateHz)));
  QosProfile profile;
  profile.reliability = QosProfile::Reliability::BestEffort;  // the next command supersedes a lost one
  profile.depth = 1;
  profile.deadline = 5 * period;   // a missed deadline = 5 commands missing in a row
  profile.lifespan = 10 * period;  // stale commands are dropped (set on both ends: Fast 2.9 reader rule)
  profile.livelinessLease = std::chrono::milliseconds(500);
  return profile;
}

QosProfile robotState() {
  QosProfile profile;
  profile.reliability = QosProfile::Reliability::BestEffort;
  profile.depth = 1;
  return profile;
}

}  // namespace qos

QosProfile qosProfileByName(std::string_view name) {
  if (name == "image") return qos::image();
  if (name == "latched") return qos::latched();
  if (name == "stream") return qos::stream();
  if (name == "command") return qos::command();
  if (name == "robot_state") return qos::robotState();
  throw std::invalid_argument("unknown QoS profile '" + std::string(name) +
                              "' (expected image, latched, stream, command or robot_state)");
}

}  // namespace sonoservo::runtime
