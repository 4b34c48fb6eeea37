// libFuzzer's entry point for one target: compiled once per fuzz executable with
// STORMER_FUZZ_FUNCTION set to one of the functions of fuzz_targets.h (see CMakeLists.txt).
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "tests/fuzz/fuzz_targets.h"

#ifndef STORMER_FUZZ_FUNCTION
#error "STORMER_FUZZ_FUNCTION must name the target function"
#endif

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  stormer::fuzz::STORMER_FUZZ_FUNCTION(std::string_view(reinterpret_cast<const char*>(data), size));
  return 0;
}
