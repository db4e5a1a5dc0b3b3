// Errors and the exit codes the command-line program maps them to.
#pragma once

#include <stdexcept>
#include <string>

namespace satinflow {

enum class ExitCode : int {
    ok = 0,
    internal = 1,     // a bug or an unexpected failure inside satinflow
    bad_input = 2,    // unreadable, broken, empty or oversized input, or bad options
    io_failure = 3,   // an output could not be written
    quality = 4,      // `check --strict`: the design has crossings, regions without lines or ends off
    time_limit = 5,   // digitizing a file took longer than --max-seconds
};

// Thrown for input the user can fix (one line, no trailing newline).
class InputError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Thrown when the work on one input runs past its time limit (checked
// between stages and before each shape; one line).
class TimeLimitError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Thrown when an output file cannot be written.
class OutputError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

}  // namespace satinflow
