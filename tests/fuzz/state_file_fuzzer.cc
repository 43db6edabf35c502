// Fuzzes the logged-state file (states.bin, read by `dlmsim render RUN_DIR`): ParseStateFile
// on the raw bytes, then every parsed frame read back as the renderer does.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_util.h"
#include "sim/state_log.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  dlmsim::fuzz::ExpectValueOrInputError([&] {
    const dlmsim::sim::StateFile f = dlmsim::sim::ParseStateFile(bytes, "fuzz/states.bin");
    double sum = 0.0;
    for (std::size_t i = 0; i < f.header.frame_count; ++i) {
      const double* frame = f.Frame(i);
      for (std::size_t k = 0; k < f.header.FrameDoubles(); ++k) sum += frame[k];
    }
    volatile double sink = sum;
    (void)sink;
  });
  return 0;
}
