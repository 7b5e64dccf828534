// Test helper process: publishes rt/robot/cmd_twist with the command QoS at 100 Hz until killed,
// so a test can SIGKILL it and watch liveliness and deadline reports on the reader side.
//   usage: dds_test_command_writer fastdds|cyclonedds DOMAIN
#include <sonoservo/runtime/messages.hpp>
#include <sonoservo/runtime/transport.hpp>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <thread>

int main(int argc, char** argv) {
  using namespace sonoservo::runtime;
  if (argc != 3) {
    std::fprintf(stderr, "usage: %s fastdds|cyclonedds DOMAIN\n", argv[0]);
    return 2;
  }
  TransportOptions options;
  options.vendor = parseVendor(argv[1]);
  options.domain = std::atoi(argv[2]);
  options.participantName = "command_writer";
  auto transport = makeTransport(options);
  auto writer = transport->createWriter("rt/robot/cmd_twist", messageType<geometry_msgs::msg::dds_::TwistStamped_>(),
                                        qos::command(100.0));
  geometry_msgs::msg::dds_::TwistStamped_ command;
  auto next = std::chrono::steady_clock::now();
  for (int sequence = 0;; ++sequence) {
    command.header().stamp().sec(sequence);
    writer->write(&command);
    next += std::chrono::milliseconds(10);
    std::this_thread::sleep_until(next);
  }
}
