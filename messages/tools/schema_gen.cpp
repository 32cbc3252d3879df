// Writes the schema files the code generators read, from the field lists (schema_text.hpp):
//
//   rovercosim_schema idl OUT             the DDS IDL of every topic
//   rovercosim_schema proto TEMPLATE OUT  TEMPLATE (idl/telemetry.proto.in) with its marker line
//                                         replaced by the step topics' protobuf messages
//
// OUT is replaced only when its text changes: once the tool is newer than OUT (it relinks when
// a messages/ header changes) the print runs at every build, a few milliseconds, and the
// vendors' generators and protoc behind it run only when the schema itself changed.
// Exit 0 written or unchanged, 2 bad use or unreadable template, 1 unwritable output.
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include "rovercosim/messages/schema_text.hpp"

namespace {

bool readFile(const std::string& path, std::string& text) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::ostringstream s;
  s << in.rdbuf();
  text = s.str();
  return true;
}

int writeIfChanged(const std::string& path, const std::string& text) {
  std::string old;
  if (readFile(path, old) && old == text) return 0;
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary);
    out << text;
    if (!out) {
      std::cerr << "rovercosim_schema: cannot write " << tmp << '\n';
      return 1;
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::cerr << "rovercosim_schema: cannot replace " << path << '\n';
    return 1;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace rovercosim::messages;
  const std::string what = argc > 1 ? argv[1] : "";
  if (what == "idl" && argc == 3) return writeIfChanged(argv[2], idlText());
  if (what == "proto" && argc == 4) {
    std::string text;
    if (!readFile(argv[2], text)) {
      std::cerr << "rovercosim_schema: cannot read the template " << argv[2] << '\n';
      return 2;
    }
    const auto at = text.find(kStepTopicsMarker);
    if (at == std::string::npos) {
      std::cerr << "rovercosim_schema: " << argv[2] << " has no line " << kStepTopicsMarker << '\n';
      return 2;
    }
    text.replace(at, kStepTopicsMarker.size(), protoStepTopicsText());
    return writeIfChanged(argv[3], text);
  }
  std::cerr << "usage: rovercosim_schema idl OUT | proto TEMPLATE OUT\n";
  return 2;
}
