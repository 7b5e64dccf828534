#include <sonoservo/recording/offline.hpp>

#include <sonoservo/mcap/reader.hpp>
#include <sonoservo/runtime/messages.hpp>

#include <cstring>
#include <deque>
#include <fstream>
#include <map>
#include <opencv2/core.hpp>

#include "sonoservo/config/scenario.hpp"
#include "sonoservo/core/features.hpp"
#include "sonoservo/graph/message_conversions.hpp"
#include "sonoservo/pipeline/image_segmenter.hpp"
#include "sonoservo/pipeline/pose_cache.hpp"
#include "sonoservo/pipeline/section_normals.hpp"
#include "sonoservo/results/plots.hpp"
#include "sonoservo/results/result_files.hpp"
#include "sonoservo/results/run_result.hpp"

namespace sonoservo::recording {

namespace {

namespace sm = sensor_msgs::msg::dds_;
namespace so = sonoservo_msgs::msg::dds_;
namespace gm = geometry_msgs::msg::dds_;

constexpr std::int64_t kMaxPoseGapNs = 20'000'000;  // robot poses come at 500 Hz: 20 ms is 10 periods
constexpr std::size_t kMaxQueuedImages = 64;        // images waiting for a pose after their stamp
constexpr std::size_t kMaxProblems = 20;

std::int64_t ns(const builtin_interfaces::msg::dds_::Time_& t) {
  return static_cast<std::int64_t>(t.sec()) * 1'000'000'000 + t.nanosec();
}

/// Decodes a recorded CDR message as its fastddsgen class (the runtime's bounded type support).
template <class Message>
bool decodeAs(std::span<const std::uint8_t> cdr, Message& out) {
  static const auto& type = runtime::messageType<Message>();
  static const auto support = type.createTypeSupport();
  if (cdr.size() > type.maxPayloadBytes) return false;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<std::uint32_t>(cdr.size()));
  std::memcpy(payload.data, cdr.data(), cdr.size());
  payload.length = static_cast<std::uint32_t>(cdr.size());
  return support->deserialize(&payload, &out);
}

class Processor {
 public:
  explicit Processor(const OfflineOptions& o)
      : options_(o),
        scenario_(config::loadScenarioFile(o.scenario, config::ScenarioPart::Servo)),
        features_(scenario_.servo.featureSet()),
        poses_(200000) {
    if (scenario_.servo.estimator) normals_.emplace(*scenario_.servo.estimator, scenario_.servo.sections);
    result_.labels = features_.labels();
  }

  OfflineReport run() {
    mcap::ReadHandler h;
    h.onMessage = [&](const mcap::MessageView& m, const mcap::Channel& c) {
      try {
        dispatch(c.topic, m.data);
      } catch (const std::exception& e) {  // one bad message costs its frame, never the run
        ++report_.skipped;
        problem(c.topic + ": " + e.what());
      }
      return true;
    };
    const auto read = mcap::readMcap(options_.input, h);
    if (read.error) report_.error = read.error->what();
    while (!waiting_.empty()) processNext(true);
    finish();
    return report_;
  }

 private:
  void dispatch(const std::string& topic, std::span<const std::uint8_t> data) {
    if (topic == "/probe/geometry") return onGeometry(data);
    if (topic == "/probe/image") return onImage(data);
    if (topic == "/probe/pose" || topic == "/robot/probe_pose") return onPose(topic, data);
    if (topic == "/servo/target") return onTarget(data);
    if (topic == "/servo/cmd_twist") return onTwist(data);
    if (topic == "/servo/desired_contour") return onDesired(data);
  }

  void problem(const std::string& why) {
    if (report_.problems.size() < kMaxProblems) report_.problems.push_back(why);
  }

  void onGeometry(std::span<const std::uint8_t> data) {
    so::ImageGeometry_ m;
    if (!decodeAs(data, m)) return void(++report_.skipped);
    ImageGeometry g = graph::fromImageGeometryMsg(m);
    try {
      g.validate();
    } catch (const std::invalid_argument& e) {
      ++report_.skipped;
      return problem(std::string("bad /probe/geometry: ") + e.what());
    }
    if (segmenter_ && segmenter_->geometry().width_px == g.width_px &&
        segmenter_->geometry().height_px == g.height_px && segmenter_->geometry().spacing_x == g.spacing_x &&
        segmenter_->geometry().spacing_y == g.spacing_y && segmenter_->geometry().origin == g.origin &&
        segmenter_->geometry().kind == g.kind)
      return;  // the same geometry again: keep the snake's track
    segmenter_ =
        std::make_unique<pipeline::ImageSegmenter>(g, pipeline::segmenterSettingsFor(scenario_),
                                                   scenario_.world.hasPhantom() ? &scenario_.world.phantom : nullptr);
  }

  void onPose(const std::string& topic, std::span<const std::uint8_t> data) {
    gm::PoseStamped_ m;
    if (!decodeAs(data, m)) return void(++report_.skipped);
    try {
      (topic == "/probe/pose" ? imagePoses_ : poses_).add(ns(m.header().stamp()), graph::fromPoseMsg(m.pose()));
    } catch (const std::invalid_argument&) {
      return void(++report_.skipped);
    }
    while (!waiting_.empty() && poseReady(waiting_.front().stamp)) processNext(false);
  }

  void onTarget(std::span<const std::uint8_t> data) {
    so::ServoTarget_ m;
    if (!decodeAs(data, m)) return void(++report_.skipped);
    if (static_cast<int>(m.s_star().size()) != features_.rows()) {
      ++report_.skipped;
      return problem("a /servo/target with " + std::to_string(m.s_star().size()) + " values for " +
                     std::to_string(features_.rows()) + " features: not used");
    }
    target_ = static_cast<int>(m.target_id());
    sStar_ = Eigen::Map<const Eigen::VectorXd>(m.s_star().data(), static_cast<Eigen::Index>(m.s_star().size()));
    desired_.clear();
  }

  void onDesired(std::span<const std::uint8_t> data) {
    so::Contour_ m;
    if (!decodeAs(data, m) || m.section_id() >= 8) return void(++report_.skipped);
    Contour c;
    c.points = graph::fromPointMsgs(m.points());
    desired_[m.section_id()] = std::move(c);
  }

  void onTwist(std::span<const std::uint8_t> data) {
    gm::TwistStamped_ m;
    if (!decodeAs(data, m)) return void(++report_.skipped);
    twists_[ns(m.header().stamp())] = graph::fromTwistMsg(m.twist());  // stamp = its image's stamp
  }

  struct Waiting {
    std::int64_t stamp;
    sm::Image_ image;
  };

  bool poseReady(std::int64_t stamp) const {
    if (imagePoses_.exact(stamp)) return true;
    const auto newest = poses_.newestStamp();
    return newest && *newest >= stamp;
  }

  void onImage(std::span<const std::uint8_t> data) {
    ++report_.images;
    Waiting w;
    if (!decodeAs(data, w.image)) return void(++report_.skipped);
    w.stamp = ns(w.image.header().stamp());
    waiting_.push_back(std::move(w));
    // Processed once a pose at or after its stamp was read (or when too many wait: no pose stream).
    while (!waiting_.empty() && (poseReady(waiting_.front().stamp) || waiting_.size() > kMaxQueuedImages))
      processNext(false);
  }

  void processNext(bool atEnd) {
    Waiting w = std::move(waiting_.front());
    waiting_.pop_front();
    std::optional<Pose> pose = imagePoses_.exact(w.stamp);
    if (!pose) pose = poses_.interpolated(w.stamp, kMaxPoseGapNs);
    if (!pose && !atEnd && waiting_.size() >= kMaxQueuedImages) problem("no pose stream around the images");
    frame(w.image, w.stamp, pose);
  }

  void frame(const sm::Image_& image, std::int64_t stamp, const std::optional<Pose>& pose) {
    if (!segmenter_) return problem("an image before any /probe/geometry");
    const auto& g = segmenter_->geometry();
    if (image.encoding() != "mono8" || image.step() < image.width() ||
        image.width() != static_cast<std::uint32_t>(g.width_px) ||
        image.height() != static_cast<std::uint32_t>(g.height_px) ||
        image.data().size() != static_cast<std::size_t>(image.step()) * image.height())
      return void(++report_.skipped);  // checked against the geometry before cv::Mat sees the sizes
    const cv::Mat pixels(static_cast<int>(image.height()), static_cast<int>(image.width()), CV_8UC1,
                         const_cast<std::uint8_t*>(image.data().data()), image.step());
    std::vector<pipeline::SegmentedContour> found;
    try {
      found = segmenter_->segment(pixels, pose);
    } catch (const std::exception& e) {
      return problem(std::string("segmentation: ") + e.what());
    }
    if (static_cast<int>(found.size()) < scenario_.servo.sections)
      return problem("frame at " + std::to_string(stamp) +
                     " ns: " + (found.empty() ? segmenter_->lastProblem() : "too few sections"));
    ++report_.segmented;
    results::TraceRow row;
    if (!t0_) t0_ = report_.firstStamp = stamp;
    row.time = static_cast<double>(stamp - *t0_) * 1e-9;
    row.target = std::max(0, target_);
    row.iteration = frames_++;
    row.phase = results::Phase::Servo;
    std::vector<Contour> sections;
    bool normals = pose && normals_.has_value();
    for (int k = 0; k < scenario_.servo.sections; ++k) {
      Contour c = found[k].contour;
      if (normals) {
        const auto e = normals_->update(found[k].id, c, *pose);
        normals = e.hasNormals() && !e.warmingUp();
        if (e.hasNormals()) c = e.contour;
      }
      sections.push_back(std::move(c));
    }
    try {
      std::vector<SectionFeatures> sf;
      for (const auto& c : sections) sf.push_back(computeSectionFeatures(c));
      row.s = features_.value(sf);
      if (normals) {
        row.interaction = features_.interaction(sf);
        ++report_.withNormals;
      }
    } catch (const std::exception& e) {
      return problem(std::string("features: ") + e.what());
    }
    if (sStar_.size() == row.s.size()) {
      row.s_star = sStar_;
      row.error = features_.error(row.s, sStar_);
      ++report_.withTarget;
    } else {
      row.s_star = Eigen::VectorXd::Constant(row.s.size(), std::nan(""));
      row.error = Eigen::VectorXd::Constant(row.s.size(), std::nan(""));
    }
    if (pose) row.pose = pose->toVector();
    row.status = pose ? (normals ? "ok" : "normals not ready") : "no pose at the image stamp";
    if (result_.trace.empty()) result_.initial_sections = sections;
    lastSections_ = sections;
    result_.trace.push_back(std::move(row));
    stamps_.push_back(stamp);
  }

  void finish() {
    // Commands come after their frame: the velocities of the last frames are filled in here.
    for (std::size_t i = 0; i < result_.trace.size(); ++i)
      if (const auto t = twists_.find(stamps_[i]); t != twists_.end()) result_.trace[i].velocity = t->second;
    results::TargetResult target;
    if (!result_.trace.empty()) {
      const auto& last = result_.trace.back();
      target.iterations = static_cast<int>(result_.trace.size());
      target.time = last.time;
      target.feature_error = last.error;
      target.feature_error_norm = last.error.allFinite() ? last.error.norm() : std::nan("");
      target.converged = last.error.allFinite() && target.feature_error_norm < scenario_.servo.control.tolerance;
      target.desired_features = last.s_star;
      for (const auto& [id, c] : desired_) target.desired_sections.push_back(c);
      target.reached_sections = lastSections_;
      result_.targets.push_back(std::move(target));
      result_.ok = true;
    }
    std::filesystem::create_directories(options_.out);
    results::writeTrace(result_, options_.out / "trace.csv");
    report_.files.push_back(options_.out / "trace.csv");
    if (options_.plots && !result_.trace.empty())
      for (auto& f : results::writePlots(result_, options_.out)) report_.files.push_back(std::move(f));
  }

  const OfflineOptions& options_;
  config::Scenario scenario_;
  FeatureSet features_;
  std::unique_ptr<pipeline::ImageSegmenter> segmenter_;
  std::optional<pipeline::SectionNormals> normals_;
  pipeline::PoseCache poses_;
  pipeline::PoseCache imagePoses_{10000};
  std::deque<Waiting> waiting_;
  std::map<std::int64_t, Twist> twists_;
  std::map<std::uint32_t, Contour> desired_;
  std::vector<Contour> lastSections_;
  std::vector<std::int64_t> stamps_;  // of the trace rows
  Eigen::VectorXd sStar_;
  int target_ = -1, frames_ = 0;
  std::optional<std::int64_t> t0_;
  results::RunResult result_;
  OfflineReport report_;
};

}  // namespace

OfflineReport processOffline(const OfflineOptions& options) {
  if (options.out.empty()) throw std::invalid_argument("play --offline: --out is required");
  Processor p(options);
  return p.run();
}

}  // namespace sonoservo::recording
