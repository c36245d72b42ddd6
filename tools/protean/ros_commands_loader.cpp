#include <dlfcn.h>

#include <cstdio>
#include <filesystem>
#include <system_error>

#include "tools/protean/ros_commands_api.hpp"

namespace protean::tools {

namespace fs = std::filesystem;

const RosCommands* load_ros_commands(std::string& why) {
  static const RosCommands* loaded = nullptr;
  static std::string failure;
  static bool tried = false;
  if (tried) {
    why = failure;
    return loaded;
  }
  tried = true;
  std::error_code error;
  const fs::path program_dir = fs::read_symlink("/proc/self/exe", error).parent_path();
  const fs::path candidates[] = {program_dir / ".." / "lib" / "libprotean_ros_commands.so",
                                 program_dir / ".." / PROTEAN_ROS_MODULE_INSTALL_REL};
  std::string looked;
  for (const fs::path& candidate : candidates) {
    const fs::path file = candidate.lexically_normal();
    looked += (looked.empty() ? "" : ", ") + file.string();
    if (!fs::is_regular_file(file)) continue;
    void* handle = dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (handle == nullptr) {
      failure = file.string() + " does not load: " + dlerror();
      why = failure;
      return nullptr;
    }
    const auto entry = reinterpret_cast<RosCommandsEntry>(dlsym(handle, "protean_ros_commands"));
    if (entry == nullptr) {
      failure = file.string() + " has no protean_ros_commands";
      why = failure;
      return nullptr;
    }
    loaded = entry();
    return loaded;
  }
  failure = "this protean has no ROS module (looked for " + looked +
            "): it is built when Debian's ROS 1 packages are installed; bash tools/setup.sh installs them and "
            "builds it (docs/ros.md)";
  why = failure;
  return nullptr;
}

const RosCommands* ros_commands_or_say(const char* command) {
  std::string why;
  const RosCommands* commands = load_ros_commands(why);
  if (commands == nullptr) std::fprintf(stderr, "protean: %s: %s\n", command, why.c_str());
  return commands;
}

}  // namespace protean::tools
