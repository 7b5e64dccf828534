#pragma once
// `sonoservo play`: republishes a recording's messages on their topics with the recorded timing
// (log_time spacing divided by `rate`) and the recorded writer QoS (offered_qos_profiles), as the
// CDR bytes that were recorded, so segmentation, estimation and the servo run on replayed images.
//
// What is not played, and why, is reported: a channel whose schema is not a type of idl/ or whose
// encoding is not ros2msg/cdr (skipped with a warning), a message that does not decode as its type
// (never published). Damage in the file ends the replay there with the reader's error (named offset);
// everything before it was played.
#include <sonoservo/runtime/transport.hpp>

#include <atomic>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace sonoservo::recording {

struct PlayerOptions {
  runtime::TransportOptions transport;
  std::string input;
  double rate = 1.0;                ///< > 0; 2 plays twice as fast
  bool loop = false;                ///< start again at the end (until stopped)
  std::vector<std::string> topics;  ///< only these (ROS 2 or DDS names); empty: all
  double delay = 1.0;               ///< s between creating the writers and the first message (discovery)
  /// Shift every header stamp (messages whose first field is std_msgs/Header) by one offset, so
  /// the first message is stamped "now": components that refuse stale stamps (the servo) accept
  /// replayed frames, and the stamps keep their relations (an image and its pose still match).
  bool restamp = false;
  /// Throws std::invalid_argument naming the bad option.
  void validate() const;
};

struct PlayReport {
  std::uint64_t published = 0;
  std::uint64_t undecodable = 0;      ///< messages that failed to decode as their type: not published
  std::vector<std::string> warnings;  ///< skipped channels, unreadable QoS
  std::optional<std::string> error;   ///< damage that ended the replay (with its byte offset)
  bool interrupted = false;           ///< `stop` was set
  int loops = 0;                      ///< passes completed
};

/// Plays `options.input` until its end (or forever with loop) or until `stop` becomes true.
/// `onPublished` (optional) is called after each message with the running count.
/// Throws std::runtime_error when the file cannot be opened or DDS refuses the participant.
PlayReport play(const PlayerOptions& options, const std::atomic<bool>& stop,
                const std::function<void(const PlayReport&)>& onPublished = {});

}  // namespace sonoservo::recording
