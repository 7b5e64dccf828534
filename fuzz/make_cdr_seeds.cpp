// Writes the seed corpus of the fuzz_cdr_* targets: a few valid samples of each message, serialised
// with the fastddsgen PubSubTypes exactly as a writer of the graph sends them. Usage:
//   make_cdr_seeds <fuzz/corpus>   (writes <dir>/cdr_<message>/seed_<n>)
#include <fastdds/rtps/common/SerializedPayload.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>

#include <sonoservo/runtime/messages.hpp>

#include "sonoservo/graph/message_conversions.hpp"

namespace {

namespace fs = std::filesystem;
namespace g = sonoservo::graph;
namespace so = sonoservo_msgs::msg::dds_;
namespace gm = geometry_msgs::msg::dds_;

template <class Message>
void write(const fs::path& dir, int index, Message sample) {
  const auto support = sonoservo::runtime::messageType<Message>().createTypeSupport();
  eprosima::fastrtps::rtps::SerializedPayload_t payload(1 << 20);
  if (!support->serialize(&sample, &payload)) throw std::runtime_error("cannot serialise a seed in " + dir.string());
  fs::create_directories(dir);
  std::ofstream(dir / ("seed_" + std::to_string(index)), std::ios::binary)
      .write(reinterpret_cast<const char*>(payload.data), payload.length);
}

std::vector<so::Point2_> square(int n, double half) {
  std::vector<Eigen::Vector2d> points;
  for (int k = 0; k < n; ++k) {
    const double a = 2 * M_PI * k / n;
    points.emplace_back(half * std::cos(a), 0.04 + half * std::sin(a));
  }
  return g::toPointMsgs(points);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2 || argv[1][0] == '-') {  // `--help` is not a corpus folder to create
    std::cerr << "usage: make_cdr_seeds <corpus dir>   (writes <dir>/cdr_<message>/seed_<n>)\n";
    return argc == 2 && std::string(argv[1]) == "--help" ? 0 : 2;
  }
  const fs::path root = argv[1];
  const auto stamp = g::toTimeMsg(g::WallClock::time_point(std::chrono::seconds(1'700'000'000)));
  for (int i = 0; i < 2; ++i) {
    sensor_msgs::msg::dds_::Image_ image;
    image.header().stamp(stamp);
    image.header().frame_id(g::frameIdWithSequence(42 + i));
    image.width(8 + 8 * i);
    image.height(6);
    image.step(image.width());
    image.encoding("mono8");
    image.data(std::vector<std::uint8_t>(image.step() * image.height(), static_cast<std::uint8_t>(200 * i)));
    write(root / "cdr_image", i, image);

    so::ImageGeometry_ geometry;
    geometry.width_px(200 + 100 * i);
    geometry.height_px(300);
    geometry.spacing_x(2e-4);
    geometry.spacing_y(2e-4);
    geometry.origin_x(-0.02);
    geometry.origin_y(0.0);
    geometry.width(geometry.width_px() * 2e-4);
    geometry.depth(0.06);
    geometry.probe_kind(static_cast<std::uint8_t>(i));
    write(root / "cdr_image_geometry", i, geometry);

    so::Contour_ contour;
    contour.header().stamp(stamp);
    contour.frame_sequence(7);
    contour.section_id(i);
    contour.points(square(4 + 12 * i, 0.01));
    contour.quality(1.0);
    write(root / "cdr_contour", i, contour);

    so::NormalField_ field;
    field.header().stamp(stamp);
    field.frame_sequence(7);
    field.points(square(4 + 12 * i, 0.01));
    std::vector<Eigen::Vector3d> normals;
    for (const auto& p : field.points()) normals.emplace_back(p.x(), p.y() - 0.04, 0.3);
    field.normals(g::toVectorMsgs(normals));
    write(root / "cdr_normal_field", i, field);

    sonoservo::Pose pose;
    pose.translation = Eigen::Vector3d(0.01 * i, 0.0, 0.05);
    gm::PoseStamped_ pose_msg;
    pose_msg.header().stamp(stamp);
    pose_msg.header().frame_id("world");
    pose_msg.pose(g::toPoseMsg(pose));
    write(root / "cdr_pose_stamped", i, pose_msg);

    gm::TwistStamped_ twist;
    twist.header().stamp(stamp);
    twist.twist(g::toTwistMsg(sonoservo::Twist::Constant(0.001 * (i + 1))));
    write(root / "cdr_twist_stamped", i, twist);

    so::ServoTarget_ target;
    target.header().stamp(stamp);
    target.target_id(i);
    target.feature_set("S3");
    if (i == 0) target.s_star({0.0, 0.04, 0.1});
    target.has_pose(i == 1);
    target.pose(g::toPoseMsg(pose));
    target.tolerance(1e-6);
    write(root / "cdr_servo_target", i, target);

    so::RobotState_ state;
    state.header().stamp(stamp);
    state.mode(static_cast<std::uint8_t>(i));
    state.probe_pose(g::toPoseMsg(pose));
    state.last_command_stamp(stamp);
    write(root / "cdr_robot_state", i, state);

    so::ServoStatus_ status;
    status.header().stamp(stamp);
    status.state(static_cast<std::uint8_t>(1 + 3 * i));
    status.target_id(1);
    status.iteration(10);
    status.error_norm(1e-3);
    if (i == 1) status.fault_reason("frame 3: contour rejected");
    write(root / "cdr_servo_status", i, status);

    so::ServoFeatures_ features;
    features.header().stamp(stamp);
    features.names({"xg", "yg", "alpha"});
    features.s({0.0, 0.04, 0.1});
    features.s_star({0.0, 0.04, 0.0});
    features.error({0.0, 0.0, 0.1});
    features.rows(3);
    features.cols(6);
    features.interaction_matrix(std::vector<double>(i == 0 ? 18 : 17, -1.0));
    write(root / "cdr_servo_features", i, features);

    gm::WrenchStamped_ wrench;
    wrench.header().stamp(stamp);
    wrench.header().frame_id("probe");
    wrench.wrench(g::toWrenchMsg(sonoservo::Vector6d::Constant(0.5 * (i + 1))));
    write(root / "cdr_wrench_stamped", i, wrench);

    so::ForceStatus_ force;
    force.header().stamp(stamp);
    force.phase(static_cast<std::uint8_t>(1 + 2 * i));
    force.axis(1);
    force.force(2.0 + i);
    force.desired(2.0);
    if (i == 1) force.fault("force 8.1 N above max 8 N: retracting");
    write(root / "cdr_force_status", i, force);
  }
  return 0;
}
