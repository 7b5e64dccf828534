#pragma once
// Delivery between components of one container without serialisation: a publisher hands the same
// std::shared_ptr<const T> to every local subscription of its topic, and DDS readers of the
// container drop samples whose writer is local (they were delivered already). DDS still carries the
// sample to other processes when there are matched readers beyond the local ones.
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <string>

namespace sonoservo::runtime {

class IntraProcessBus {
 public:
  using Delivery = std::function<void(const std::shared_ptr<const void>& sample)>;
  using ReaderId = std::uint64_t;

  ReaderId addReader(const std::string& topic, Delivery deliver);
  void removeReader(const std::string& topic, ReaderId id);
  std::size_t readerCount(const std::string& topic) const;
  /// Calls every local reader of the topic (on the caller's thread; readers only enqueue).
  void deliver(const std::string& topic, const std::shared_ptr<const void>& sample) const;

  void addLocalWriter(std::uint64_t handle);
  void removeLocalWriter(std::uint64_t handle);
  bool isLocalWriter(std::uint64_t handle) const;

 private:
  mutable std::mutex mutex_;
  std::map<std::string, std::map<ReaderId, Delivery>> readers_;
  std::multiset<std::uint64_t> localWriters_;
  ReaderId nextId_ = 1;
};

}  // namespace sonoservo::runtime
