#include <sonoservo/bridge/web_assets.hpp>

#include <map>

namespace sonoservo::bridge {

const std::map<std::string, std::string>& webFiles();  // generated (embed_web.cmake)

HttpResponse webAsset(const std::string& path) {
  const std::string name = path == "/" || path.starts_with("/?") ? "index.html" : path.substr(1);
  const auto& files = webFiles();
  const auto it = files.find(name);
  if (it == files.end()) return {};
  const std::string type = name.ends_with(".html") ? "text/html; charset=utf-8"
                           : name.ends_with(".js") ? "text/javascript; charset=utf-8"
                                                   : "text/plain";
  return {200, type, it->second};
}

}  // namespace sonoservo::bridge
