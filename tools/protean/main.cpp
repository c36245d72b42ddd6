// protean: headless patrol-robot simulations with fictive-temporary obstacles.
#include <csignal>
#include <string>
#include <vector>

#include "tools/protean/command_line.hpp"

int main(int argc, char** argv) {
  // Past a file size limit a write fails (and the run says so) instead of killing us.
  std::signal(SIGXFSZ, SIG_IGN);
  return protean::tools::run_command_line(std::vector<std::string>(argv + 1, argv + argc));
}
