#include "sonoservo/estimation/parameters.hpp"

#include <cmath>
#include <sstream>

namespace sonoservo::estimation {
namespace {

[[noreturn]] void reject(const std::string& parameter, double value, const std::string& rule) {
  std::ostringstream message;
  message << "estimator parameter '" << parameter << "' = " << value << " is invalid: " << rule;
  throw InvalidParameter(message.str());
}

}  // namespace

Method parseMethod(const std::string& name) {
  if (name == "straight_line") return Method::StraightLine;
  if (name == "curved_line") return Method::CurvedLine;
  if (name == "quadric") return Method::Quadric;
  if (name == "kalman") return Method::Kalman;
  throw InvalidParameter("unknown normal estimator '" + name +
                         "' (expected straight_line, curved_line, quadric or kalman)");
}

std::string methodName(Method method) {
  switch (method) {
    case Method::StraightLine: return "straight_line";
    case Method::CurvedLine: return "curved_line";
    case Method::Quadric: return "quadric";
    case Method::Kalman: return "kalman";
  }
  return "unknown";
}

StartUp parseStartUp(const std::string& name) {
  if (name == "sls_then_rls") return StartUp::SlsThenRecursive;
  if (name == "sls_only") return StartUp::SlsOnly;
  if (name == "rls_only") return StartUp::RecursiveOnly;
  throw InvalidParameter("unknown estimator start_up '" + name + "' (expected sls_then_rls, sls_only or rls_only)");
}

std::string startUpName(StartUp start_up) {
  switch (start_up) {
    case StartUp::SlsThenRecursive: return "sls_then_rls";
    case StartUp::SlsOnly: return "sls_only";
    case StartUp::RecursiveOnly: return "rls_only";
  }
  return "unknown";
}

int parameterDimension(Method method) { return method == Method::StraightLine ? 4 : 6; }

EstimatorParameters EstimatorParameters::defaultsFor(Method method) {
  EstimatorParameters p;
  switch (method) {
    case Method::StraightLine:  // SCENARIOS C1
      p.beta = 0.95;
      p.f0 = 1e8;
      p.n_ls = 10;
      break;
    case Method::CurvedLine:  // SCENARIOS F1
    case Method::Kalman:
      p.beta = 0.9;
      p.f0 = 5e3;
      p.n_ls = 20;
      break;
    case Method::Quadric:  // SCENARIOS C10
      p.beta = 1.0;
      p.f0 = 1e2;
      p.epsilon0 = 1e-20;
      p.n_ls = 21;
      p.segment_points = 21;
      break;
  }
  return p;
}

void EstimatorParameters::validate(int dimension) const {
  if (!(beta > 0.0 && beta <= 1.0)) reject("beta", beta, "must lie in (0, 1]");
  if (!(f0 > 0.0) || !std::isfinite(f0)) reject("f0", f0, "must be finite and > 0");
  const double b0 = effectiveBeta0();
  if (!(b0 > 0.0) || !std::isfinite(b0)) reject("beta0", b0, "must be finite and > 0");
  if (f0 > 1.0 / b0 * (1.0 + 1e-12)) reject("f0", f0, "must satisfy f0 <= 1/beta0 (METHOD 9.7)");
  if (!(epsilon0 >= 0.0) || !std::isfinite(epsilon0)) reject("epsilon0", epsilon0, "must be finite and >= 0");
  if (n_ls < 1 || n_ls < dimension) reject("n_ls", n_ls, "must be >= dim Theta = " + std::to_string(dimension));
  if (segment_points < 7 || segment_points % 2 == 0) reject("segment_points", segment_points, "must be odd and >= 7");
  if (!(length_scale > 0.0) || !std::isfinite(length_scale))
    reject("length_scale", length_scale, "must be finite and > 0");
  if (!(kalman_measurement_sigma > 0.0) || !std::isfinite(kalman_measurement_sigma))
    reject("kalman_measurement_sigma", kalman_measurement_sigma, "must be finite and > 0");
  if (!(kalman_process_sigma >= 0.0) || !std::isfinite(kalman_process_sigma))
    reject("kalman_process_sigma", kalman_process_sigma, "must be finite and >= 0");
}

}  // namespace sonoservo::estimation
