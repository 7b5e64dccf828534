# Writes OUT (a C++ source) holding each file of FILES as a string: the live page in the binary.
# Run at build time: cmake -DOUT=... -DFILES="a;b" -P embed_web.cmake
set(body "// Generated from components/bridge/web by embed_web.cmake. Do not edit.\n#include <map>\n#include <string>\n\nnamespace sonoservo::bridge {\n\nconst std::map<std::string, std::string>& webFiles() {\n  static const std::map<std::string, std::string> files{\n")
foreach(f ${FILES})
  get_filename_component(name ${f} NAME)
  file(READ ${f} text)
  string(APPEND body "    {\"${name}\", R\"sonoservo_web(${text})sonoservo_web\"},\n")
endforeach()
string(APPEND body "  };\n  return files;\n}\n\n}  // namespace sonoservo::bridge\n")
file(WRITE ${OUT} "${body}")
