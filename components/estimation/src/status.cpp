#include "sonoservo/estimation/status.hpp"

namespace sonoservo::estimation {

std::string healthName(Health health) {
  switch (health) {
    case Health::Ok: return "ok";
    case Health::WarmingUp: return "warming_up";
    case Health::Degraded: return "degraded";
    case Health::Fault: return "fault";
  }
  return "unknown";
}

namespace {
// Severity order used by downgrade(): a fault outranks everything, warming up outranks degraded
// because the controller must not servo on it.
int severity(Health h) {
  switch (h) {
    case Health::Ok: return 0;
    case Health::Degraded: return 1;
    case Health::WarmingUp: return 2;
    case Health::Fault: return 3;
  }
  return 3;
}
}  // namespace

void EstimationStatus::downgrade(Health worse, const std::string& why) {
  if (severity(worse) > severity(health)) health = worse;
  if (!why.empty()) reason = reason.empty() ? why : reason + "; " + why;
}

}  // namespace sonoservo::estimation
