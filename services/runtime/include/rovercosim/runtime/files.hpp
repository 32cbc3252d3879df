// Whole files in and out: the one reader of a text file and the one atomic writer the runtime
// and the commands use.
#pragma once

#include <string>
#include <string_view>

namespace rovercosim::runtime {

/// Reads a whole file; throws std::invalid_argument naming the file when it cannot be read.
std::string readTextFile(const std::string& path);

/// Writes `bytes` to `path` through a temporary file and a rename: a reader never sees half a
/// file. Throws std::runtime_error naming the file when it cannot be written.
void writeFileAtomic(const std::string& path, std::string_view bytes);

}  // namespace rovercosim::runtime
