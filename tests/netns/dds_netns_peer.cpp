// Test helper process for the multi-host test: one end of a DDS link between two network
// namespaces. `publish` writes a pose stream and 640x480 images until killed; `expect` subscribes
// and exits 0 once it has received the requested number of each (1 on timeout, printing counts).
//   usage: dds_netns_peer publish|expect VENDOR DOMAIN INTERFACE PEER [COUNT] [TIMEOUT_S]
// INTERFACE "loopback" keeps the runtime's default (127.0.0.1 only), to show it cannot reach out.
#include <sonoservo/runtime/messages.hpp>
#include <sonoservo/runtime/transport.hpp>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>

namespace {

using namespace sonoservo::runtime;
using Pose = geometry_msgs::msg::dds_::PoseStamped_;
using Image = sensor_msgs::msg::dds_::Image_;

TransportOptions optionsFrom(char** argv) {
  TransportOptions options;
  options.vendor = parseVendor(argv[2]);
  options.domain = std::atoi(argv[3]);
  options.participantName = std::string("netns_") + argv[1];
  if (std::string(argv[4]) != "loopback") {
    options.network.interfaceAddress = argv[4];
    options.network.peers = {argv[5]};
  }
  return options;
}

Image makeImage() {
  Image image;
  image.width(640);
  image.height(480);
  image.encoding("mono8");
  image.step(640);
  image.data().assign(640 * 480, 0);
  for (std::size_t i = 0; i < image.data().size(); ++i) image.data()[i] = static_cast<std::uint8_t>(i * 7);
  return image;
}

int publish(Transport& transport) {
  auto poses = transport.createWriter("rt/probe/pose", messageType<Pose>(), qos::stream());
  auto images = transport.createWriter("rt/probe/image", messageType<Image>(), qos::image());
  Pose pose;
  Image image = makeImage();
  auto next = std::chrono::steady_clock::now();
  for (int sequence = 0;; ++sequence) {
    pose.header().stamp().sec(sequence);
    image.header().stamp().sec(sequence);
    poses->write(&pose);
    images->write(&image);
    next += std::chrono::milliseconds(40);
    std::this_thread::sleep_until(next);
  }
}

int expect(Transport& transport, int count, double timeoutSeconds) {
  std::atomic<int> poses{0}, images{0}, badImages{0};
  auto poseReader = transport.createReader("rt/probe/pose", messageType<Pose>(), qos::stream(),
                                           [&](void*, const SampleMeta&) { ++poses; });
  const Image reference = makeImage();
  auto imageReader = transport.createReader("rt/probe/image", messageType<Image>(), qos::image(),
                                            [&](void* sample, const SampleMeta&) {
                                              const auto& image = *static_cast<const Image*>(sample);
                                              if (image.data() == reference.data())
                                                ++images;
                                              else
                                                ++badImages;
                                            });
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeoutSeconds);
  while (std::chrono::steady_clock::now() < end && (poses < count || images < count))
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  std::printf("poses %d images %d corrupted_images %d\n", poses.load(), images.load(), badImages.load());
  return poses >= count && images >= count && badImages == 0 ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 6) {
    std::fprintf(stderr, "usage: %s publish|expect VENDOR DOMAIN INTERFACE PEER [COUNT] [TIMEOUT_S]\n", argv[0]);
    return 2;
  }
  try {
    auto transport = makeTransport(optionsFrom(argv));
    const std::string mode = argv[1];
    if (mode == "publish") return publish(*transport);
    return expect(*transport, argc > 6 ? std::atoi(argv[6]) : 20, argc > 7 ? std::atof(argv[7]) : 20.0);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "dds_netns_peer: %s\n", e.what());
    return 2;
  }
}
