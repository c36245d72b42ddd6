#pragma once
// The protean program's command line: every subcommand parsed and run, bad input said
// once for all of them. main() runs it once; a worker process (worker_command.cpp) runs
// it for each job it is given, in the same process.

#include <string>
#include <vector>

namespace protean::tools {

/// Runs `arguments` (after the program name) as `protean` would; returns the exit status.
int run_command_line(const std::vector<std::string>& arguments);

}  // namespace protean::tools
