#pragma once
// Human-readable (YAML) text of any idl/ message, for `sonoservo topic echo`. Field names and order
// are the IDL's; byte arrays (image data) are shortened to their length and first bytes.
#include <sonoservo/runtime/message_type.hpp>
#include <sonoservo/runtime/transport.hpp>

#include <functional>
#include <memory>
#include <string>

namespace sonoservo::runtime {

/// `sample` points to the generated class of `type`; throws std::invalid_argument for unknown types.
std::string formatMessage(const MessageType& type, const void* sample);

/// Subscribes with observerQos() and hands each sample's YAML text to `print` (on a DDS thread).
std::unique_ptr<RawReader> echoTopic(Transport& transport, const std::string& topic, const MessageType& type,
                                     std::function<void(const std::string& yaml)> print);

}  // namespace sonoservo::runtime
