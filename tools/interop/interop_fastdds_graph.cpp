// A plain Fast DDS program against a running sonoservo graph, built from idl/ with fastddsgen and
// sharing no code with sonoservo: it reads rt/probe/image and rt/robot/cmd_twist, publishes one
// target on rt/servo/target (a desired probe pose) and waits until rt/servo/status reports that
// target reached. Exit 0 when it saw >= 25 images, >= 100 commands and the target reached.
//
//   usage: interop_fastdds_graph DOMAIN TARGET_ID X Y Z QX QY QZ QW TOLERANCE [SECONDS]
//   loopback: FASTRTPS_DEFAULT_PROFILES_FILE=.../bringup/dds/fastdds_loopback.xml
#include "geometry_msgsPubSubTypes.h"
#include "sensor_msgsPubSubTypes.h"
#include "sonoservo_msgsPubSubTypes.h"

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <thread>

using namespace eprosima::fastdds::dds;

namespace {

template <class Qos>
void latchedQos(Qos& qos) {
  qos.reliability().kind = RELIABLE_RELIABILITY_QOS;
  qos.durability().kind = TRANSIENT_LOCAL_DURABILITY_QOS;
  qos.history().kind = KEEP_LAST_HISTORY_QOS;
  qos.history().depth = 1;
}

DataReader* makeReader(DomainParticipant* participant, Subscriber* subscriber, TopicDataType* type, const char* name,
                       bool latched) {
  TypeSupport support(type);
  support.register_type(participant);
  Topic* topic = participant->create_topic(name, support.get_type_name(), TOPIC_QOS_DEFAULT);
  DataReaderQos qos = DATAREADER_QOS_DEFAULT;
  if (latched) {
    latchedQos(qos);
  } else {
    qos.reliability().kind = BEST_EFFORT_RELIABILITY_QOS;
    qos.history().kind = KEEP_LAST_HISTORY_QOS;
    qos.history().depth = 1;
  }
  return subscriber->create_datareader(topic, qos);
}

template <class T>
int drain(DataReader* reader, T& sample) {
  int count = 0;
  SampleInfo info;
  while (reader->take_next_sample(&sample, &info) == ReturnCode_t::RETCODE_OK)
    if (info.valid_data) ++count;
  return count;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 11) {
    std::fprintf(stderr, "usage: %s DOMAIN TARGET_ID X Y Z QX QY QZ QW TOLERANCE [SECONDS]\n", argv[0]);
    return 2;
  }
  const int domain = std::atoi(argv[1]);
  const unsigned targetId = static_cast<unsigned>(std::atoi(argv[2]));
  const int seconds = argc > 11 ? std::atoi(argv[11]) : 60;

  auto* factory = DomainParticipantFactory::get_instance();
  DomainParticipant* participant = factory->create_participant(domain, PARTICIPANT_QOS_DEFAULT);
  if (!participant) {
    std::fprintf(stderr, "interop_fastdds_graph: no participant\n");
    return 2;
  }
  Subscriber* subscriber = participant->create_subscriber(SUBSCRIBER_QOS_DEFAULT);
  DataReader* images =
      makeReader(participant, subscriber, new sensor_msgs::msg::dds_::Image_PubSubType(), "rt/probe/image", false);
  DataReader* commands = makeReader(participant, subscriber, new geometry_msgs::msg::dds_::TwistStamped_PubSubType(),
                                    "rt/robot/cmd_twist", false);
  DataReader* status = makeReader(participant, subscriber, new sonoservo_msgs::msg::dds_::ServoStatus_PubSubType(),
                                  "rt/servo/status", true);

  TypeSupport targetType(new sonoservo_msgs::msg::dds_::ServoTarget_PubSubType());
  targetType.register_type(participant);
  Topic* targetTopic = participant->create_topic("rt/servo/target", targetType.get_type_name(), TOPIC_QOS_DEFAULT);
  DataWriterQos writerQos = DATAWRITER_QOS_DEFAULT;
  latchedQos(writerQos);
  DataWriter* writer = participant->create_publisher(PUBLISHER_QOS_DEFAULT)->create_datawriter(targetTopic, writerQos);
  if (!images || !commands || !status || !writer) {
    std::fprintf(stderr, "interop_fastdds_graph: no reader/writer\n");
    return 2;
  }

  sonoservo_msgs::msg::dds_::ServoTarget_ target;
  target.header().frame_id("world");
  target.target_id(targetId);
  target.has_pose(true);
  target.pose().position().x(std::atof(argv[3]));
  target.pose().position().y(std::atof(argv[4]));
  target.pose().position().z(std::atof(argv[5]));
  target.pose().orientation().x(std::atof(argv[6]));
  target.pose().orientation().y(std::atof(argv[7]));
  target.pose().orientation().z(std::atof(argv[8]));
  target.pose().orientation().w(std::atof(argv[9]));
  target.tolerance(std::atof(argv[10]));
  writer->write(&target);

  sensor_msgs::msg::dds_::Image_ image;
  geometry_msgs::msg::dds_::TwistStamped_ command;
  sonoservo_msgs::msg::dds_::ServoStatus_ state;
  int imageCount = 0, commandCount = 0;
  bool reached = false;
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(seconds);
  while (std::chrono::steady_clock::now() < end && !(reached && imageCount >= 25 && commandCount >= 100)) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    imageCount += drain(images, image);
    commandCount += drain(commands, command);
    SampleInfo info;
    while (status->take_next_sample(&state, &info) == ReturnCode_t::RETCODE_OK)
      // STATE_CONVERGED = 2, STATE_FINISHED = 5 (sonoservo_msgs.idl)
      if (info.valid_data && state.target_id() == targetId && (state.state() == 2 || state.state() == 5))
        reached = true;
  }
  std::printf("interop_fastdds_graph: images %d commands %d target %u reached %d\n", imageCount, commandCount, targetId,
              reached ? 1 : 0);
  participant->delete_contained_entities();
  factory->delete_participant(participant);
  return reached && imageCount >= 25 && commandCount >= 100 ? 0 : 1;
}
