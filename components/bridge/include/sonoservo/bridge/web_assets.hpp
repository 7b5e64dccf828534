#pragma once
// The live page (components/bridge/web/), compiled into the executable so `sonoservo bridge`
// serves it from anywhere: GET / -> index.html, /live.js, /cdr.js; anything else is 404.
#include <sonoservo/bridge/websocket_server.hpp>

#include <string>

namespace sonoservo::bridge {

HttpResponse webAsset(const std::string& path);

}  // namespace sonoservo::bridge
