// Fuzzes a batch run directory as `dlmsim batch --resume` and `dlmsim batch merge` read it
// back: summary.json (written by a worker's `dlmsim run`) or error.json (written by the batch
// for a run that crashed or timed out), through LoadRunDir, then every aggregate built from
// the outcome (batch.json, batch.csv, JUnit XML, the success-rate table).
//
// Input: summary.json text, optionally followed by "\n--- error.json\n" and error.json text.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "batch/plan.h"
#include "batch/results.h"
#include "fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string input(reinterpret_cast<const char*>(data), size);
  static const std::string kSplit = "\n--- error.json\n";
  const std::size_t split = input.find(kSplit);
  const std::string summary = input.substr(0, split);
  const std::string error = split == std::string::npos ? "" : input.substr(split + kSplit.size());

  const auto& sandbox = dlmsim::fuzz::Sandbox::Get();
  const auto dir = sandbox.Path("run");
  std::filesystem::create_directories(dir);
  std::filesystem::remove(dir / "summary.json");
  std::filesystem::remove(dir / "error.json");
  dlmsim::fuzz::WriteFile(dir / "summary.json", reinterpret_cast<const std::uint8_t*>(summary.data()), summary.size());
  if (split != std::string::npos) {
    dlmsim::fuzz::WriteFile(dir / "error.json", reinterpret_cast<const std::uint8_t*>(error.data()), error.size());
  }
  dlmsim::fuzz::ExpectValueOrInputError([&] {
    (void)dlmsim::batch::HasCompleteSummary(dir.string());
    const auto outcome = dlmsim::batch::LoadRunDir(dir.string());
    if (!outcome) return;
    dlmsim::batch::Plan plan;
    plan.name = "fuzz";
    dlmsim::batch::RunSpec run;
    run.id = "station_keeping-0000-00000000";
    run.scenario = "station_keeping";
    run.scenario_file = "scenarios/station_keeping.yaml";
    run.overrides = {"seed=2"};
    run.group = {{"scenario", "station_keeping"}};
    plan.runs = {run};
    const std::vector<dlmsim::batch::RunOutcome> outcomes = {*outcome};
    const dlmsim::batch::BatchHeader header{&plan, dlmsim::batch::Shard{0, 1}};
    (void)dlmsim::batch::FailureText(*outcome);
    (void)dlmsim::batch::ErrorJson(*outcome);
    (void)dlmsim::batch::BatchExitCode(outcomes);
    const auto out = sandbox.Path("aggregates");
    std::filesystem::create_directories(out);
    dlmsim::batch::WriteAggregates(header, plan.runs, outcomes, out.string(), (out / "junit.xml").string());
  });
  return 0;
}
