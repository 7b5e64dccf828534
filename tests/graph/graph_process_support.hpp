#pragma once
// A launched graph as the tests see it from outside: the `sonoservo launch` process (forked, its
// output in a log file), its container children found through /proc, and an independent DDS
// participant recording the robot's pose and the servo's status with arrival times.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "../dds/typed_probe.hpp"
#include <sonoservo/runtime/qos.hpp>
#include <sonoservo/runtime/topic_tools.hpp>

namespace sonoservo::graph_test {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

inline std::string slurp(const fs::path& file) {
  std::ifstream in(file);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

inline fs::path freshDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("sonoservo_" + name + "_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

/// Runs `executable ARGS` (each argument quoted) with its output into `log`; its exit status, 128 +
/// the signal when it was killed.
inline int runLogged(const std::string& executable, const std::vector<std::string>& args, const fs::path& log) {
  std::string command = executable;
  for (const auto& a : args) command += " '" + a + "'";
  command += " > '" + log.string() + "' 2>&1";
  const int raw = std::system(command.c_str());
  return WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
}

/// The container child of `launcher` named `name` (its command line says `container ... --name NAME`), or -1.
inline pid_t containerPid(pid_t launcher, const std::string& name) {
  for (const auto& entry : fs::directory_iterator("/proc")) {
    const std::string pid = entry.path().filename();
    if (pid.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream stat(entry.path() / "stat");
    std::string line;
    std::getline(stat, line);
    const auto close = line.rfind(')');
    if (close == std::string::npos) continue;
    std::istringstream rest(line.substr(close + 2));
    char state;
    pid_t ppid;
    rest >> state >> ppid;
    if (ppid != launcher) continue;
    std::string cmdline = slurp(entry.path() / "cmdline");
    std::replace(cmdline.begin(), cmdline.end(), '\0', ' ');
    if (cmdline.find(" container ") != std::string::npos && cmdline.find("--name " + name + " ") != std::string::npos)
      return std::stoi(pid);
  }
  return -1;
}

/// Processes whose command line mentions `text` (e.g. a test's own launch file): orphans included.
inline int processesMentioning(const std::string& text) {
  int count = 0;
  for (const auto& entry : fs::directory_iterator("/proc")) {
    const std::string pid = entry.path().filename();
    if (pid.find_first_not_of("0123456789") != std::string::npos || std::stoi(pid) == getpid()) continue;
    std::string cmdline = slurp(entry.path() / "cmdline");
    std::replace(cmdline.begin(), cmdline.end(), '\0', ' ');
    if (cmdline.find(text) != std::string::npos) ++count;
  }
  return count;
}

/// `sonoservo launch FILE --domain D --out DIR --no-plots`, output in DIR/log.txt.
class LaunchedGraph {
 public:
  LaunchedGraph(const std::string& exe, const fs::path& launchFile, int domain, const fs::path& dir) : dir_(dir) {
    pid_ = fork();
    if (pid_ == 0) {
      const std::string log = (dir / "log.txt").string();
      if (!freopen(log.c_str(), "w", stdout) || !freopen(log.c_str(), "a", stderr)) _exit(126);
      execl(exe.c_str(), exe.c_str(), "launch", launchFile.c_str(), "--domain", std::to_string(domain).c_str(), "--out",
            dir.c_str(), "--no-plots", nullptr);
      _exit(127);
    }
  }
  ~LaunchedGraph() {
    if (pid_ > 0 && !status_) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
  }
  pid_t pid() const { return pid_; }
  /// Exit status once the launcher ended by itself within `timeout`; else it is killed and -1 returned.
  int wait(std::chrono::seconds timeout) {
    int raw = 0;
    if (!test::waitFor([&] { return waitpid(pid_, &raw, WNOHANG) == pid_; }, timeout)) {
      kill(pid_, SIGKILL);
      waitpid(pid_, &raw, 0);
      status_ = -1;
      return -1;
    }
    status_ = WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
    return *status_;
  }
  std::string log() const { return slurp(dir_ / "log.txt"); }

 private:
  fs::path dir_;
  pid_t pid_ = -1;
  std::optional<int> status_;
};

/// `executable ARGS` in the background (output in `log`), interrupted (SIGINT) at the end of its
/// scope and killed if it has not ended 20 s later.
class Background {
 public:
  Background(const std::string& executable, const std::vector<std::string>& args, const fs::path& log) {
    pid_ = fork();
    if (pid_ == 0) {
      if (!freopen(log.c_str(), "w", stdout) || !freopen(log.c_str(), "a", stderr)) _exit(126);
      std::vector<char*> argv{const_cast<char*>(executable.c_str())};
      for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
      argv.push_back(nullptr);
      execv(executable.c_str(), argv.data());
      _exit(127);
    }
  }
  ~Background() {
    if (pid_ <= 0) return;
    kill(pid_, SIGINT);
    int raw = 0;
    if (!test::waitFor([&] { return waitpid(pid_, &raw, WNOHANG) == pid_; }, std::chrono::seconds(20))) {
      kill(pid_, SIGKILL);
      waitpid(pid_, &raw, 0);
    }
  }
  Background(const Background&) = delete;
  Background& operator=(const Background&) = delete;

 private:
  pid_t pid_ = -1;
};

/// An independent participant (Fast DDS) recording rt/robot/probe_pose and rt/servo/status.
class GraphObserver {
 public:
  struct PoseArrival {
    Clock::time_point at;
    Eigen::Vector3d position;
  };
  struct StatusArrival {
    Clock::time_point at;
    int state;
    std::string reason;
  };

  explicit GraphObserver(int domain)
      : transport_(test::transportFor(runtime::Vendor::FastDds, domain, "fault_observer")) {
    poses_reader_ = transport_->createReader(
        "rt/robot/probe_pose", runtime::messageType<geometry_msgs::msg::dds_::PoseStamped_>(), runtime::observerQos(),
        [this](void* sample, const runtime::SampleMeta&) {
          const auto& p = static_cast<const geometry_msgs::msg::dds_::PoseStamped_*>(sample)->pose().position();
          std::lock_guard l(mutex_);
          poses_.push_back({Clock::now(), Eigen::Vector3d(p.x(), p.y(), p.z())});
        });
    status_reader_ =
        transport_->createReader("rt/servo/status", runtime::messageType<sonoservo_msgs::msg::dds_::ServoStatus_>(),
                                 runtime::qos::latched(), [this](void* sample, const runtime::SampleMeta&) {
                                   const auto* s = static_cast<const sonoservo_msgs::msg::dds_::ServoStatus_*>(sample);
                                   std::lock_guard l(mutex_);
                                   statuses_.push_back({Clock::now(), s->state(), s->fault_reason()});
                                 });
  }

  /// The probe moved between two pose samples that arrived after `since`.
  bool movedAfter(Clock::time_point since) const {
    std::lock_guard l(mutex_);
    for (std::size_t i = 1; i < poses_.size(); ++i)
      if (poses_[i].at > since && (poses_[i].position - poses_[i - 1].position).norm() > 1e-9) return true;
    return false;
  }
  /// Arrival time of the last pose sample in (since, until] that differs from its predecessor (or `since`).
  Clock::time_point lastMoveAfter(Clock::time_point since, Clock::time_point until = Clock::time_point::max()) const {
    std::lock_guard l(mutex_);
    Clock::time_point last = since;
    for (std::size_t i = 1; i < poses_.size(); ++i)
      if (poses_[i].at > since && poses_[i].at <= until && (poses_[i].position - poses_[i - 1].position).norm() > 1e-9)
        last = poses_[i].at;
    return last;
  }
  /// Arrival time of the last pose sample (or `since` when none came after it).
  Clock::time_point lastPoseAfter(Clock::time_point since) const {
    std::lock_guard l(mutex_);
    return !poses_.empty() && poses_.back().at > since ? poses_.back().at : since;
  }
  std::size_t posesAfter(Clock::time_point since) const {
    std::lock_guard l(mutex_);
    return static_cast<std::size_t>(
        std::count_if(poses_.begin(), poses_.end(), [&](const PoseArrival& p) { return p.at > since; }));
  }
  /// The first status whose fault reason contains `text`, if any.
  std::optional<StatusArrival> firstStatusWith(const std::string& text) const {
    std::lock_guard l(mutex_);
    for (const auto& s : statuses_)
      if (s.reason.find(text) != std::string::npos) return s;
    return std::nullopt;
  }
  /// Arrival times of the statuses whose reason contains `text` and of the status after each
  /// (end = time_point::max() while it lasts): the episodes of that fault.
  std::vector<std::pair<Clock::time_point, Clock::time_point>> episodesWith(const std::string& text) const {
    std::lock_guard l(mutex_);
    std::vector<std::pair<Clock::time_point, Clock::time_point>> out;
    for (std::size_t i = 0; i < statuses_.size(); ++i) {
      if (statuses_[i].reason.find(text) == std::string::npos) continue;
      if (i > 0 && statuses_[i - 1].reason.find(text) != std::string::npos) continue;  // same episode
      std::size_t k = i + 1;
      while (k < statuses_.size() && statuses_[k].reason.find(text) != std::string::npos) ++k;
      out.push_back({statuses_[i].at, k < statuses_.size() ? statuses_[k].at : Clock::time_point::max()});
    }
    return out;
  }
  std::string statusLog() const {
    std::lock_guard l(mutex_);
    std::string out;
    for (const auto& s : statuses_) out += std::to_string(s.state) + " " + s.reason + "\n";
    return out;
  }

 private:
  std::unique_ptr<runtime::Transport> transport_;
  mutable std::mutex mutex_;
  std::vector<PoseArrival> poses_;
  std::vector<StatusArrival> statuses_;
  std::unique_ptr<runtime::RawReader> poses_reader_, status_reader_;
};

}  // namespace sonoservo::graph_test
