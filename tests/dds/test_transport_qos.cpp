// Safety QoS across the four vendor pairs: latching, deadline miss detection, incompatible QoS reports.
#include "typed_probe.hpp"

#include <gtest/gtest.h>

namespace sonoservo::test {
namespace {

using Kind = runtime::TransportEvent::Kind;
using namespace std::chrono_literals;
using TwistStamped = geometry_msgs::msg::dds_::TwistStamped_;
using ServoTarget = sonoservo_msgs::msg::dds_::ServoTarget_;

class QosAcrossVendors : public ::testing::TestWithParam<VendorPair> {};

TEST_P(QosAcrossVendors, TransientLocalDeliversTheLastValueToALateReader) {
  const VendorPair pair = GetParam();
  const int domain = testDomain(4 + pair.index);
  auto writerSide = transportFor(pair.writer, domain, "latch_writer");
  auto readerSide = transportFor(pair.reader, domain, "latch_reader");
  auto writer =
      writerSide->createWriter("rt/servo/target", runtime::messageType<ServoTarget>(), runtime::qos::latched());
  const ServoTarget older = makeSample<ServoTarget>(1);
  const ServoTarget latest = makeSample<ServoTarget>(2);
  writer->write(&older);
  writer->write(&latest);  // keep last 1: only this one is latched

  Collector<ServoTarget> late(*readerSide, "rt/servo/target", runtime::qos::latched());
  ASSERT_TRUE(waitFor([&] { return late.count() >= 1; })) << "late reader never got the latched sample";
  std::this_thread::sleep_for(200ms);  // nothing else may follow
  EXPECT_EQ(late.count(), 1u);
  EXPECT_TRUE(late.first() == latest);
}

TEST_P(QosAcrossVendors, DeadlineMissIsReportedOnBothEnds) {
  const VendorPair pair = GetParam();
  const int domain = testDomain(8 + pair.index);
  auto writerSide = transportFor(pair.writer, domain, "deadline_writer");
  auto readerSide = transportFor(pair.reader, domain, "deadline_reader");
  const runtime::QosProfile qos = runtime::qos::command(50.0);  // deadline 100 ms
  EventLog writerEvents;
  auto writer =
      writerSide->createWriter("rt/robot/cmd_twist", runtime::messageType<TwistStamped>(), qos, writerEvents.handler());
  Collector<TwistStamped> reader(*readerSide, "rt/robot/cmd_twist", qos);
  ASSERT_TRUE(waitFor([&] { return writer->matchedReaders() == 1 && reader.reader->matchedWriters() == 1; }));

  const TwistStamped command = makeSample<TwistStamped>(4);
  writer->write(&command);
  ASSERT_TRUE(waitFor([&] { return reader.count() >= 1; }));
  const int missesBefore = reader.events.countOf(Kind::DeadlineMissed);
  // The writer stops: within a few deadlines both ends must notice.
  EXPECT_TRUE(waitFor([&] { return reader.events.countOf(Kind::DeadlineMissed) > missesBefore; }, 3s))
      << "reader did not report the missed deadline";
  EXPECT_TRUE(waitFor([&] { return writerEvents.countOf(Kind::DeadlineMissed) > 0; }, 3s))
      << "writer did not report the missed deadline";
}

TEST_P(QosAcrossVendors, IncompatibleReliabilityIsReportedAndNothingMatches) {
  const VendorPair pair = GetParam();
  const int domain = testDomain(12 + pair.index);
  auto writerSide = transportFor(pair.writer, domain, "incompatible_writer");
  auto readerSide = transportFor(pair.reader, domain, "incompatible_reader");
  runtime::QosProfile bestEffort = runtime::qos::stream();
  bestEffort.reliability = runtime::QosProfile::Reliability::BestEffort;
  const runtime::QosProfile reliable = runtime::qos::stream();
  EventLog writerEvents;
  auto writer = writerSide->createWriter("rt/servo/features", runtime::messageType<TwistStamped>(), bestEffort,
                                         writerEvents.handler());
  Collector<TwistStamped> reader(*readerSide, "rt/servo/features", reliable);

  auto incompatibleReliability = [](const EventLog& log) {
    for (const auto& e : log.snapshot())
      if (e.kind == Kind::IncompatibleQos && e.policy == "RELIABILITY") return true;
    return false;
  };
  EXPECT_TRUE(waitFor([&] { return incompatibleReliability(reader.events); })) << "reader side silent";
  EXPECT_TRUE(waitFor([&] { return incompatibleReliability(writerEvents); })) << "writer side silent";
  EXPECT_EQ(writer->matchedReaders(), 0);
  EXPECT_EQ(reader.reader->matchedWriters(), 0);
}

INSTANTIATE_TEST_SUITE_P(VendorPairs, QosAcrossVendors, ::testing::ValuesIn(kVendorPairs),
                         [](const auto& info) { return pairName(info.param); });

}  // namespace
}  // namespace sonoservo::test
