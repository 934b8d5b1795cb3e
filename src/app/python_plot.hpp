#pragma once
// Drawing a figure with one of the Python helpers in scripts/ (matplotlib): the interpreter is
// /usr/bin/python3 (Debian's, with matplotlib) unless CRATER_PYTHON names another. A figure
// that cannot be drawn is not an error for the commands that draw one: they say
// "plot not written: WHY" and keep their CSV files, which are the result.
#include <string>
#include <vector>

namespace crater::app {

// scripts/NAME beside the program (build/crater -> scripts/) or in the source tree crater was
// compiled from; "" if neither has it.
std::string find_script(const std::string& name);

// Runs scripts/`script` with `args` (each passed as one word) and waits for it; "" when it
// exited 0 and `output` exists afterwards (it is removed first), else why not: no Python, no
// script, or the script's last line of output (e.g. "matplotlib is not available ...").
std::string run_python_plot(const std::string& script, const std::vector<std::string>& args, const std::string& output);

}  // namespace crater::app
