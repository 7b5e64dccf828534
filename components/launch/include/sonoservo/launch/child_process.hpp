#pragma once
// A child process the launcher starts and must always reap: one container of a launch file.
// Each child gets its own process group, so a Ctrl-C in the terminal reaches only the launcher,
// which then stops the containers in a safe order (control first, robot last).
#include <sys/types.h>

#include <chrono>
#include <optional>
#include <string>
#include <vector>

namespace sonoservo::launch {

class ChildProcess {
 public:
  /// fork + execv(argv[0], argv); throws std::runtime_error when the program cannot be started.
  static ChildProcess spawn(const std::vector<std::string>& argv);

  ChildProcess(ChildProcess&& other) noexcept;
  ChildProcess& operator=(ChildProcess&& other) noexcept;
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;
  /// A child still running is killed (SIGKILL) and reaped: never a zombie or an orphan.
  ~ChildProcess();

  pid_t pid() const { return pid_; }
  /// Reaps without blocking; false once it exited.
  bool running();
  void signal(int sig) const;
  /// Waits up to `timeout` for the exit; the exit status (128 + signal when killed) or nothing.
  std::optional<int> waitFor(std::chrono::milliseconds timeout);
  /// SIGINT, wait `grace`, then SIGKILL; returns the exit status.
  int stop(std::chrono::milliseconds grace);
  std::optional<int> exitStatus() const { return status_; }

 private:
  explicit ChildProcess(pid_t pid) : pid_(pid) {}
  void reaped(int raw);
  pid_t pid_ = -1;
  std::optional<int> status_;
};

}  // namespace sonoservo::launch
