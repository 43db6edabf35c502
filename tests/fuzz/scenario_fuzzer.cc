// Fuzzes scenario loading as `dlmsim run/validate SCENARIO --set k=v...` does it: the
// scenario YAML file (written to the sandbox's scenarios/ directory, so pilot references
// resolve as in the repository) with `--set` overrides, then the pilot the scenario names as
// `dlmsim run` reads it: a trace (.csv) or a pilot file built with the `operator.*` overrides.
//
// Input: leading lines "--set key=value" are overrides (in order); the rest is the file.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "fuzz_util.h"
#include "pilot/scripted.h"
#include "pilot/trace.h"
#include "scenario/scenario.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string input(reinterpret_cast<const char*>(data), size);
  std::vector<std::string> overrides;
  std::size_t pos = 0;
  static const std::string kSet = "--set ";
  while (input.compare(pos, kSet.size(), kSet) == 0) {
    const std::size_t end = input.find('\n', pos);
    const std::size_t stop = end == std::string::npos ? input.size() : end;
    overrides.push_back(input.substr(pos + kSet.size(), stop - pos - kSet.size()));
    pos = end == std::string::npos ? input.size() : end + 1;
  }
  const auto& sandbox = dlmsim::fuzz::Sandbox::Get();
  const std::string path = sandbox.Path("scenarios/fuzz.yaml").string();
  dlmsim::fuzz::WriteFile(path, data + pos, size - pos);
  dlmsim::fuzz::ExpectValueOrInputError([&] {
    const dlmsim::scenario::Scenario s = dlmsim::scenario::LoadScenario(path, overrides);
    (void)dlmsim::scenario::ScenarioName(s);
    if (s.pilot.size() > 4 && s.pilot.compare(s.pilot.size() - 4, 4, ".csv") == 0) {  // as src/sim/simulation.cc
      (void)dlmsim::pilot::TraceReplay(dlmsim::pilot::ReadTraceFile(s.pilot));
    } else {
      (void)dlmsim::pilot::MakePilot(s.pilot, s.operator_settings, s.seed);
    }
  });
  return 0;
}
