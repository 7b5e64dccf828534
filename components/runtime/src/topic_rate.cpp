#include <sonoservo/runtime/messages.hpp>
#include <sonoservo/runtime/topic_tools.hpp>

#include <algorithm>
#include <cmath>
#include <mutex>
#include <thread>

namespace sonoservo::runtime {

const MessageType* findMessageType(std::string_view ddsTypeName) {
  const MessageType* found = nullptr;
  std::apply(
      [&](auto... messages) {
        ((messageType<decltype(messages)>().ddsTypeName == ddsTypeName ? (found = &messageType<decltype(messages)>())
                                                                       : found),
         ...);
      },
      AllMessages{});
  return found;
}

QosProfile observerQos(int depth) {
  QosProfile qos;
  qos.reliability = QosProfile::Reliability::BestEffort;
  qos.depth = depth;
  return qos;
}

RateStatistics rateOf(const std::vector<std::chrono::steady_clock::time_point>& arrivals) {
  RateStatistics stats;
  stats.samples = arrivals.size();
  if (arrivals.size() < 2) return stats;
  std::vector<double> periods;
  for (std::size_t i = 1; i < arrivals.size(); ++i)
    periods.push_back(std::chrono::duration<double>(arrivals[i] - arrivals[i - 1]).count());
  double sum = 0.0;
  for (double p : periods) sum += p;
  stats.meanPeriod = sum / periods.size();
  stats.minPeriod = *std::min_element(periods.begin(), periods.end());
  stats.maxPeriod = *std::max_element(periods.begin(), periods.end());
  double squares = 0.0;
  for (double p : periods) squares += (p - stats.meanPeriod) * (p - stats.meanPeriod);
  stats.stddevPeriod = std::sqrt(squares / periods.size());
  const double span = std::chrono::duration<double>(arrivals.back() - arrivals.front()).count();
  stats.rateHz = span > 0.0 ? periods.size() / span : 0.0;
  return stats;
}

RateStatistics measureRate(Transport& transport, const std::string& topic, const MessageType& type,
                           std::chrono::milliseconds window) {
  std::mutex mutex;
  std::vector<std::chrono::steady_clock::time_point> arrivals;
  {
    auto reader = transport.createReader(topic, type, observerQos(), [&](void*, const SampleMeta&) {
      const auto now = std::chrono::steady_clock::now();
      std::lock_guard lock(mutex);
      arrivals.push_back(now);
    });
    std::this_thread::sleep_for(window);
  }  // reader gone: no more arrivals
  return rateOf(arrivals);
}

}  // namespace sonoservo::runtime
