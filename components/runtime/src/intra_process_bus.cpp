#include <sonoservo/runtime/intra_process_bus.hpp>

#include <vector>

namespace sonoservo::runtime {

IntraProcessBus::ReaderId IntraProcessBus::addReader(const std::string& topic, Delivery deliver) {
  std::lock_guard lock(mutex_);
  const ReaderId id = nextId_++;
  readers_[topic][id] = std::move(deliver);
  return id;
}

void IntraProcessBus::removeReader(const std::string& topic, ReaderId id) {
  std::lock_guard lock(mutex_);
  auto found = readers_.find(topic);
  if (found == readers_.end()) return;
  found->second.erase(id);
  if (found->second.empty()) readers_.erase(found);
}

std::size_t IntraProcessBus::readerCount(const std::string& topic) const {
  std::lock_guard lock(mutex_);
  auto found = readers_.find(topic);
  return found == readers_.end() ? 0 : found->second.size();
}

void IntraProcessBus::deliver(const std::string& topic, const std::shared_ptr<const void>& sample) const {
  std::vector<Delivery> targets;
  {
    std::lock_guard lock(mutex_);
    auto found = readers_.find(topic);
    if (found == readers_.end()) return;
    for (const auto& [id, deliverTo] : found->second) targets.push_back(deliverTo);
  }
  for (const auto& deliverTo : targets) deliverTo(sample);
}

void IntraProcessBus::addLocalWriter(std::uint64_t handle) {
  std::lock_guard lock(mutex_);
  localWriters_.insert(handle);
}

void IntraProcessBus::removeLocalWriter(std::uint64_t handle) {
  std::lock_guard lock(mutex_);
  if (auto found = localWriters_.find(handle); found != localWriters_.end()) localWriters_.erase(found);
}

bool IntraProcessBus::isLocalWriter(std::uint64_t handle) const {
  std::lock_guard lock(mutex_);
  return localWriters_.count(handle) > 0;
}

}  // namespace sonoservo::runtime
