// libprotean_ros_commands.so: the ROS 1 commands' one entry point
// (tools/protean/ros_commands_api.hpp). Its calls into protean resolve against the
// program that loads it, as a plugin's do.
#include "tools/protean/ros_commands_api.hpp"

namespace protean::ros_bridge {
int export_run(const tools::ExportRequest& request);
int drive_run(const tools::DriveRequest& request);
}  // namespace protean::ros_bridge

extern "C" [[gnu::visibility("default")]] const protean::tools::RosCommands* protean_ros_commands() {
  static const protean::tools::RosCommands commands{&protean::ros_bridge::export_run, &protean::ros_bridge::drive_run};
  return &commands;
}
