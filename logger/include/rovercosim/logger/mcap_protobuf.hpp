// Protobuf schema helper for MCAP: the "protobuf" schema encoding stores a serialized
// google.protobuf.FileDescriptorSet that lets readers decode messages without .proto files.
#pragma once

#include <string>

namespace google::protobuf {
class Descriptor;
}  // namespace google::protobuf

namespace rovercosim::logger {

/// Serialized FileDescriptorSet holding the file of `descriptor` and all its transitive
/// dependencies, each file once, dependencies before the files that import them.
std::string buildFileDescriptorSet(const google::protobuf::Descriptor& descriptor);

}  // namespace rovercosim::logger
