#pragma once
// protean export and protean ros run ROS 1 code, which lives in a module of its own
// (libprotean_ros_commands.so, built when Debian's ROS packages are found; tools/ros/): the
// program links no ROS library, so it runs, installs and ships in a wheel without them.
// The program parses the command line and loads the module when one of these commands
// runs; the module's code calls back into the program's libraries, as a plugin does.

#include <string>

#include "tools/protean/run_command.hpp"

namespace protean::tools {

struct ExportRequest {
  std::string run_dir;
  std::string bag;  ///< absolute; checked writable (and --overwrite) by the program first
};

struct DriveRequest {
  RunCommandOptions run;
  bool realtime = false;
  double command_timeout_s = 10.0;
  double wait_s = 30.0;
};

/// The module's commands; each returns the exit status.
struct RosCommands {
  int (*export_bag)(const ExportRequest& request) = nullptr;
  int (*drive)(const DriveRequest& request) = nullptr;
};

/// The module's one entry point (its symbol: protean_ros_commands).
extern "C" const RosCommands* protean_ros_commands();
using RosCommandsEntry = const RosCommands* (*)();

/// The module beside this program (the build tree's lib/, or the installed
/// lib/protean/), loaded once; null when there is none or it does not load, with `why`
/// saying so for people.
const RosCommands* load_ros_commands(std::string& why);
/// The same, saying why there is none on stderr as "protean: COMMAND: why".
const RosCommands* ros_commands_or_say(const char* command);

}  // namespace protean::tools
