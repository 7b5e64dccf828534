#pragma once
// `sonoservo record`: subscribes to the graph's topics (found in discovery, of either vendor) and
// writes the CDR bytes of every sample as received into an MCAP file in rosbag2's layout
// (ros2_layout.hpp). Samples are never decoded or re-serialised.
//
// Threads: DDS listener threads queue samples (a bounded byte budget: beyond it a sample is dropped
// and counted, never blocking DDS); one writer thread owns the file. poll() runs discovery and
// subscribes to new topics; the caller drives it (the CLI every 200 ms).
// Error policy: bad options throw std::invalid_argument; a refused write (full disk) stops the
// recording with a valid file up to the last chunk (mcap/writer.hpp) and sets RecorderStats::error.
#include <sonoservo/mcap/writer.hpp>
#include <sonoservo/runtime/transport.hpp>

#include <chrono>
#include <memory>
#include <string>
#include <vector>

namespace sonoservo::recording {

struct RecorderOptions {
  runtime::TransportOptions transport;
  std::string output = "recording.mcap";
  std::vector<std::string> topics;  ///< ROS 2 or DDS names ("/probe/image", "rt/probe/image")
  bool all = false;                 ///< every topic with a writer (`topics` must then be empty)
  mcap::WriterOptions writer;
  std::size_t queueBytes = std::size_t{512} << 20;  ///< samples waiting for the disk, at most
  /// Throws std::invalid_argument: neither topics nor all, both, queueBytes < 1 MiB, bad writer options.
  void validate() const;
};

struct RecordedTopic {
  std::string topic;  ///< ROS 2 name
  std::string type;   ///< ROS 2 type name
  std::uint64_t messages = 0;
};

struct RecorderStats {
  std::vector<RecordedTopic> topics;
  std::uint64_t messages = 0;        ///< written to the file
  std::uint64_t bytes = 0;           ///< CDR bytes written
  std::uint64_t dropped = 0;         ///< samples refused by a full queue
  std::uint64_t lost = 0;            ///< samples DDS reported lost before they reached us
  std::vector<std::string> skipped;  ///< topics not recorded (unknown type), with the reason
  std::string error;                 ///< why recording stopped early (empty: it did not)
};

class Recorder {
 public:
  explicit Recorder(RecorderOptions options);  ///< creates the file and joins the domain
  ~Recorder();                                 ///< stop()
  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;

  /// Subscribes to topics discovered since the last call.
  void poll();
  RecorderStats stats() const;
  /// Unsubscribes, writes what is queued, closes the file. Idempotent.
  RecorderStats stop();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace sonoservo::recording
