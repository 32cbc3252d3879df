// FileDescriptorSet builder for the MCAP "protobuf" schema encoding.
#include "rovercosim/logger/mcap_protobuf.hpp"

#include <google/protobuf/descriptor.h>
#include <google/protobuf/descriptor.pb.h>

#include <set>
#include <string>

namespace rovercosim::logger {
namespace {

// Post-order walk: a file is added after everything it imports, which is the order readers
// (protobufjs, DescriptorPool::BuildFile) need when loading the set file by file.
void addFile(const google::protobuf::FileDescriptor* file, std::set<std::string>& seen,
             google::protobuf::FileDescriptorSet& set) {
  if (!seen.insert(file->name()).second) return;
  for (int i = 0; i < file->dependency_count(); ++i) addFile(file->dependency(i), seen, set);
  file->CopyTo(set.add_file());
}

}  // namespace

std::string buildFileDescriptorSet(const google::protobuf::Descriptor& descriptor) {
  google::protobuf::FileDescriptorSet set;
  std::set<std::string> seen;
  addFile(descriptor.file(), seen, set);
  return set.SerializeAsString();
}

}  // namespace rovercosim::logger
