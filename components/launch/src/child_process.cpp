#include "sonoservo/launch/child_process.hpp"

#include <fcntl.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <stdexcept>
#include <thread>

namespace sonoservo::launch {

ChildProcess ChildProcess::spawn(const std::vector<std::string>& argv) {
  if (argv.empty()) throw std::runtime_error("spawn: empty command line");
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  int pipe_fds[2];  // reports an exec failure to the parent (close-on-exec: empty on success)
  if (pipe2(pipe_fds, O_CLOEXEC) != 0) throw std::runtime_error(std::string("pipe2: ") + std::strerror(errno));
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
  if (pid == 0) {
    setpgid(0, 0);
    prctl(PR_SET_PDEATHSIG, SIGINT);  // a launcher that dies (even by SIGKILL) still stops its containers
    ::signal(SIGINT, SIG_DFL);
    ::signal(SIGTERM, SIG_DFL);
    close(pipe_fds[0]);
    execv(args[0], args.data());
    const int error = errno;
    [[maybe_unused]] auto n = write(pipe_fds[1], &error, sizeof error);
    _exit(127);
  }
  setpgid(pid, pid);  // both sides, so there is no race with an early signal
  close(pipe_fds[1]);
  int error = 0;
  const auto got = read(pipe_fds[0], &error, sizeof error);
  close(pipe_fds[0]);
  ChildProcess child(pid);
  if (got == sizeof error) {
    child.waitFor(std::chrono::seconds(1));
    throw std::runtime_error("cannot start '" + argv[0] + "': " + std::strerror(error));
  }
  return child;
}

ChildProcess::ChildProcess(ChildProcess&& other) noexcept : pid_(other.pid_), status_(other.status_) {
  other.pid_ = -1;
}

ChildProcess& ChildProcess::operator=(ChildProcess&& other) noexcept {
  if (this != &other) {
    this->~ChildProcess();
    pid_ = other.pid_;
    status_ = other.status_;
    other.pid_ = -1;
  }
  return *this;
}

ChildProcess::~ChildProcess() {
  if (pid_ > 0 && running()) {
    ::kill(pid_, SIGKILL);
    waitFor(std::chrono::seconds(5));
  }
}

void ChildProcess::reaped(int raw) {
  status_ = WIFEXITED(raw) ? WEXITSTATUS(raw) : WIFSIGNALED(raw) ? 128 + WTERMSIG(raw) : 255;
}

bool ChildProcess::running() {
  if (pid_ <= 0 || status_) return false;
  int raw = 0;
  const pid_t r = waitpid(pid_, &raw, WNOHANG);
  if (r == pid_) {
    reaped(raw);
    return false;
  }
  return r == 0;
}

void ChildProcess::signal(int sig) const {
  if (pid_ > 0 && !status_) ::kill(pid_, sig);
}

std::optional<int> ChildProcess::waitFor(std::chrono::milliseconds timeout) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  while (running()) {
    if (std::chrono::steady_clock::now() >= end) return std::nullopt;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return status_;
}

int ChildProcess::stop(std::chrono::milliseconds grace) {
  if (!running()) return status_.value_or(0);
  signal(SIGINT);
  if (auto s = waitFor(grace)) return *s;
  signal(SIGKILL);
  return waitFor(std::chrono::seconds(5)).value_or(255);
}

}  // namespace sonoservo::launch
