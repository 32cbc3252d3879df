// What this build of rovercosim was made from, for the titles of its plots.
#pragma once

#include <string>

namespace rovercosim::logger {

/// `git describe --always --dirty` of the source tree at build time (e.g. "32e13ff",
/// "32e13ff-dirty"), or "unknown" when it was built outside git. Defined in a source file the
/// build generates (cmake/build_commit.cmake).
std::string buildCommit();

}  // namespace rovercosim::logger
