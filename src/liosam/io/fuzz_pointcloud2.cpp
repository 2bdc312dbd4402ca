// libFuzzer entry point: bytes -> PointCloud2 (fuzz_cloud_bytes.hpp) -> decodeCloud. A broken
// promise of the decoder traps; out-of-bounds reads are caught by the sanitizers.
// Built by scripts/fuzz_pointcloud2.sh (clang, -fsanitize=fuzzer,address,undefined) and
// replayed deterministically by fuzz_pointcloud2_test.cpp (any compiler).
#include <cstddef>
#include <cstdint>

#include "liosam/io/fuzz_cloud_bytes.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (!liosam::io::runFuzzInput(data, size).consistent) __builtin_trap();
  return 0;
}
