// Every message type round-trips, field for field, in all four writer -> reader vendor pairs.
#include "typed_probe.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <tuple>

namespace sonoservo::test {
namespace {

using runtime::AllMessages;

class PubSubAllTypes : public ::testing::TestWithParam<VendorPair> {};

// One endpoint pair per type, all created before waiting, so discovery is paid once.
template <class T>
struct TypeRoundTrip {
  std::unique_ptr<Collector<T>> collector;
  std::unique_ptr<runtime::RawWriter> writer;
  T sent = makeSample<T>(3);
};

TEST_P(PubSubAllTypes, EverySampleArrivesFieldForField) {
  const VendorPair pair = GetParam();
  const int domain = testDomain(pair.index);
  auto writerSide = transportFor(pair.writer, domain, "writer_side");
  auto readerSide = transportFor(pair.reader, domain, "reader_side");
  const runtime::QosProfile qos = runtime::qos::stream();

  std::apply(
      [&](auto... roundTrips) {
        auto setUp = [&](auto& trip) {
          using T = std::decay_t<decltype(trip.sent)>;
          std::string topic = "rt/test/" + runtime::messageType<T>().ddsTypeName;
          std::replace(topic.begin(), topic.end(), ':', '_');  // ':' is not allowed in topic names
          trip.collector = std::make_unique<Collector<T>>(*readerSide, topic, qos);
          trip.writer = writerSide->createWriter(topic, runtime::messageType<T>(), qos);
        };
        (setUp(roundTrips), ...);
        auto matched = [&](auto& trip) {
          return trip.writer->matchedReaders() == 1 && trip.collector->reader->matchedWriters() == 1;
        };
        ASSERT_TRUE(waitFor([&] { return (matched(roundTrips) && ...); })) << "not all types matched";
        (roundTrips.writer->write(&roundTrips.sent), ...);
        ASSERT_TRUE(waitFor([&] { return ((roundTrips.collector->count() >= 1) && ...); }))
            << "not every sample arrived";
        auto check = [&](auto& trip) {
          EXPECT_TRUE(trip.collector->first() == trip.sent)
              << "field mismatch for " << runtime::messageType<std::decay_t<decltype(trip.sent)>>().ddsTypeName;
        };
        (check(roundTrips), ...);
      },
      std::apply([](auto... types) { return std::tuple<TypeRoundTrip<decltype(types)>...>{}; }, AllMessages{}));
}

INSTANTIATE_TEST_SUITE_P(VendorPairs, PubSubAllTypes, ::testing::ValuesIn(kVendorPairs),
                         [](const auto& info) { return pairName(info.param); });

}  // namespace
}  // namespace sonoservo::test
