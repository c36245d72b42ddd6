// A libFuzzer target that fails on purpose (an uncaught exception on any input starting
// with 'c'), to test that the fuzz runner reports a finding as a failure, never a skip.
#include <cstddef>
#include <cstdint>
#include <stdexcept>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 0 && data[0] == 'c') throw std::runtime_error("a deliberate finding");
  return 0;
}
