#include "sonoservo/estimation/normal_estimator.hpp"

#include <stdexcept>
#include <string>

#include "batched_estimator.hpp"

namespace sonoservo::estimation {

void EstimationFrame::validate(Eigen::Index point_count) const {
  if (points_initial.cols() != point_count)
    throw std::invalid_argument("estimation frame: " + std::to_string(points_initial.cols()) + " points, expected " +
                                std::to_string(point_count));
  if (image_tangents.cols() != point_count)
    throw std::invalid_argument("estimation frame: " + std::to_string(image_tangents.cols()) + " tangents, expected " +
                                std::to_string(point_count));
  if (!points_initial.allFinite()) throw std::invalid_argument("estimation frame: non-finite point");
  if (!image_tangents.allFinite()) throw std::invalid_argument("estimation frame: non-finite tangent");
  if (!probe_R_initial.allFinite()) throw std::invalid_argument("estimation frame: non-finite rotation sRi");
}

std::unique_ptr<NormalEstimator> makeNormalEstimator(Method method, const EstimatorParameters& parameters,
                                                     int point_count) {
  using namespace detail;
  switch (method) {
    case Method::StraightLine:
      return std::make_unique<BatchedEstimator<StraightLineModel>>(method, parameters, point_count, StraightLineModel{},
                                                                   Recursion::StabilisedRls);
    case Method::CurvedLine:
      return std::make_unique<BatchedEstimator<CurvedLineModel>>(method, parameters, point_count, CurvedLineModel{},
                                                                 Recursion::StabilisedRls);
    case Method::Kalman:
      return std::make_unique<BatchedEstimator<CurvedLineModel>>(method, parameters, point_count, CurvedLineModel{},
                                                                 Recursion::Kalman);
    case Method::Quadric: {
      if (parameters.segment_points > point_count)
        throw InvalidParameter("estimator parameter 'segment_points' = " + std::to_string(parameters.segment_points) +
                               " exceeds the contour point count " + std::to_string(point_count));
      QuadricModel model;
      model.half_segment = (parameters.segment_points - 1) / 2;
      return std::make_unique<BatchedEstimator<QuadricModel>>(method, parameters, point_count, model,
                                                              Recursion::StabilisedRls);
    }
  }
  throw InvalidParameter("makeNormalEstimator: unknown method");
}

}  // namespace sonoservo::estimation
