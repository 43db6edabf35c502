// Fuzzes pilot files (pilots/*.yaml) as `dlmsim run` reads them: LoadPilotFile on the input
// written to the sandbox's pilots/ directory, then the pilot built from the parsed spec and
// stepped for a moment (the behaviours take their validated params from the file).
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_util.h"
#include "pilot/scripted.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto& sandbox = dlmsim::fuzz::Sandbox::Get();
  const std::string path = sandbox.Path("pilots/fuzz.yaml").string();
  dlmsim::fuzz::WriteFile(path, data, size);
  dlmsim::fuzz::ExpectValueOrInputError([&] {
    const dlmsim::pilot::PilotSpec spec = dlmsim::pilot::LoadPilotFile(path);
    dlmsim::pilot::ScriptedPilot pilot(spec, spec.settings, /*seed=*/1);
    dlmsim::pilot::Observation obs;
    dlmsim::pilot::Intent intent;
    for (int i = 0; i < 100; ++i) {
      obs.time_s = 0.001 * i;
      pilot.Act(obs, &intent);
    }
  });
  return 0;
}
