// A plain Fast DDS program, built from idl/ with fastddsgen and sharing no code with sonoservo.
// It reads TwistStamped samples on rt/interop/to_plain and answers each on rt/interop/from_plain
// with linear.x doubled and frame_id prefixed by "fastdds:". Reliable, volatile, keep last 10.
//
//   usage: interop_fastdds_echo DOMAIN [SECONDS]    (exits after SECONDS, default 30, or SIGTERM)
//   loopback: FASTRTPS_DEFAULT_PROFILES_FILE=.../bringup/dds/fastdds_loopback.xml
#include "geometry_msgsPubSubTypes.h"

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <thread>

using namespace eprosima::fastdds::dds;

namespace {
volatile std::sig_atomic_t stopRequested = 0;
void onSignal(int) { stopRequested = 1; }

template <class Qos>
void echoQos(Qos& qos) {
  qos.reliability().kind = RELIABLE_RELIABILITY_QOS;
  qos.durability().kind = VOLATILE_DURABILITY_QOS;
  qos.history().kind = KEEP_LAST_HISTORY_QOS;
  qos.history().depth = 10;
}
}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s DOMAIN [SECONDS]\n", argv[0]);
    return 2;
  }
  const int domain = std::atoi(argv[1]);
  const int seconds = argc > 2 ? std::atoi(argv[2]) : 30;
  std::signal(SIGTERM, onSignal);
  std::signal(SIGINT, onSignal);

  auto* factory = DomainParticipantFactory::get_instance();
  // PARTICIPANT_QOS_DEFAULT = the XML default profile when FASTRTPS_DEFAULT_PROFILES_FILE is set.
  DomainParticipant* participant = factory->create_participant(domain, PARTICIPANT_QOS_DEFAULT);
  if (!participant) {
    std::fprintf(stderr, "interop_fastdds_echo: no participant\n");
    return 2;
  }
  TypeSupport type(new geometry_msgs::msg::dds_::TwistStamped_PubSubType());
  type.register_type(participant);
  Topic* inTopic = participant->create_topic("rt/interop/to_plain", type.get_type_name(), TOPIC_QOS_DEFAULT);
  Topic* outTopic = participant->create_topic("rt/interop/from_plain", type.get_type_name(), TOPIC_QOS_DEFAULT);
  DataReaderQos readerQos = DATAREADER_QOS_DEFAULT;
  echoQos(readerQos);
  DataWriterQos writerQos = DATAWRITER_QOS_DEFAULT;
  echoQos(writerQos);
  DataReader* reader = participant->create_subscriber(SUBSCRIBER_QOS_DEFAULT)->create_datareader(inTopic, readerQos);
  DataWriter* writer = participant->create_publisher(PUBLISHER_QOS_DEFAULT)->create_datawriter(outTopic, writerQos);
  if (!reader || !writer) {
    std::fprintf(stderr, "interop_fastdds_echo: no reader/writer\n");
    return 2;
  }

  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(seconds);
  int echoed = 0;
  geometry_msgs::msg::dds_::TwistStamped_ sample;
  SampleInfo info;
  while (!stopRequested && std::chrono::steady_clock::now() < end) {
    reader->wait_for_unread_message(eprosima::fastrtps::Duration_t(0, 100000000));
    while (reader->take_next_sample(&sample, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      sample.header().frame_id("fastdds:" + sample.header().frame_id());
      sample.twist().linear().x(sample.twist().linear().x() * 2.0);
      writer->write(&sample);
      ++echoed;
    }
  }
  std::printf("interop_fastdds_echo: echoed %d samples\n", echoed);
  participant->delete_contained_entities();
  factory->delete_participant(participant);
  return 0;
}
