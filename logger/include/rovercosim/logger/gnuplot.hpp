// The one gnuplot driver: every plot of the project (the standard run plots, the study report's
// figures) is a gnuplot script run through here.
#pragma once

#include <string>

namespace rovercosim::logger {

/// Path of the gnuplot executable found on PATH, empty if there is none.
std::string findGnuplot();

/// gnuplot single-quoted string: '' escapes a quote.
std::string gnuplotQuoted(const std::string& text);

/// Runs gnuplot on the script file `script_path`. Throws std::runtime_error when gnuplot is
/// missing or fails, with what gnuplot printed.
void runGnuplot(const std::string& script_path);

}  // namespace rovercosim::logger
