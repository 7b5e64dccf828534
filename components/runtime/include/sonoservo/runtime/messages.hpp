#pragma once
// Every message class generated from idl/ (message_list.hpp), declared to the runtime. Components include this and use
// the generated classes directly (e.g. sensor_msgs::msg::dds_::Image_).
#include <sonoservo/msgs/fastdds/builtin_interfacesPubSubTypes.h>
#include <sonoservo/msgs/fastdds/geometry_msgsPubSubTypes.h>
#include <sonoservo/msgs/fastdds/sensor_msgsPubSubTypes.h>
#include <sonoservo/msgs/fastdds/sonoservo_msgsPubSubTypes.h>
#include <sonoservo/msgs/fastdds/std_msgsPubSubTypes.h>

#include <sonoservo/runtime/message_list.hpp>
#include <sonoservo/runtime/message_type.hpp>

#include <tuple>

#define SONOSERVO_DECLARE_LISTED_MESSAGE(module, Name, limit) \
  SONOSERVO_DECLARE_MESSAGE_MAX(module::msg::dds_, Name, sonoservo::runtime::limit);
SONOSERVO_FOR_EACH_MESSAGE(SONOSERVO_DECLARE_LISTED_MESSAGE)
#undef SONOSERVO_DECLARE_LISTED_MESSAGE

namespace sonoservo::runtime {

/// Every declared message, for tests and tools that iterate over all types.
#define SONOSERVO_ONE_TUPLE(module, Name, limit) std::tuple<module::msg::dds_::Name>{},
using AllMessages = decltype(std::tuple_cat(SONOSERVO_FOR_EACH_MESSAGE(SONOSERVO_ONE_TUPLE) std::tuple<>{}));
#undef SONOSERVO_ONE_TUPLE

}  // namespace sonoservo::runtime
