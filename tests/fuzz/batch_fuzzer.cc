// Fuzzes batch/sweep files as `dlmsim batch FILE --set k=v...` expands them: ExpandPlan on
// the input written to the sandbox's scenarios/batches/ directory (so `../station_keeping.yaml`
// resolves to the shipped scenarios), then the run list written as plan.json and read back
// the way `dlmsim batch merge` reads it; a plan that does not survive the round trip is a
// finding too.
//
// Input: leading lines "--set key=value" are command-line overrides; the rest is the file.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "batch/plan.h"
#include "core/schema.h"
#include "fuzz_util.h"

namespace {

// ExpandPlan validates every run with a full LoadScenario (~1 ms each at -O3, 10-25 ms in
// this ASan build), so a five-byte `seeds: 9999` is a time-out, not a parser bug: inputs
// whose expansion could exceed this many runs are skipped.
constexpr double kMaxFuzzRuns = 16;

double Count(const YAML::Node& n) { return n && n.IsSequence() ? std::max<double>(1, n.size()) : 1; }

// Product of the value-list lengths of a `grid` mapping (nested sections included).
double GridPoints(const YAML::Node& n, int depth) {
  if (!n || !n.IsMap() || depth > 8) return 1;
  double p = 1;
  for (const auto& kv : n) p *= kv.second.IsMap() ? GridPoints(kv.second, depth + 1) : Count(kv.second);
  return p;
}

// An upper bound of the runs ExpandPlan would validate (1 when the text does not parse).
double RunsBound(const std::string& text) {
  YAML::Node root;
  try {
    root = dlmsim::LoadYamlString(text, "fuzz.yaml");
  } catch (const std::exception&) {
    return 1;
  }
  if (!root.IsMap()) return 1;
  double seeds = Count(root["seeds"]);
  if (root["seeds"] && root["seeds"].IsScalar()) {
    try {
      seeds = std::max<double>(1, root["seeds"].as<double>());
    } catch (const YAML::Exception&) {
    }
  }
  return Count(root["runs"]) * Count(root["scenarios"]) * GridPoints(root["grid"], 0) * seeds;
}

void CheckRoundTrip(const dlmsim::batch::Plan& plan) {
  try {
    const std::string text = dlmsim::batch::PlanToJson(plan).dump(2);  // as WritePlan does
    const dlmsim::batch::Plan back = dlmsim::batch::PlanFromJson(dlmsim::batch::Json::parse(text), "plan.json");
    bool same = back.name == plan.name && back.group_by == plan.group_by && back.runs.size() == plan.runs.size();
    for (std::size_t i = 0; same && i < plan.runs.size(); ++i) {
      same = back.runs[i].id == plan.runs[i].id && back.runs[i].overrides == plan.runs[i].overrides &&
             back.runs[i].group == plan.runs[i].group;
    }
    if (!same) {
      std::fprintf(stderr, "fuzz: plan.json does not read back to the same plan\n");
      std::abort();
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzz: plan.json round trip threw: %s\n", e.what());
    std::abort();
  }
}

}  // namespace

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
  if (!(RunsBound(input.substr(pos)) <= kMaxFuzzRuns)) return -1;  // not added to the corpus
  const auto& sandbox = dlmsim::fuzz::Sandbox::Get();
  const std::string path = sandbox.Path("scenarios/batches/fuzz.yaml").string();
  dlmsim::fuzz::WriteFile(path, data + pos, size - pos);
  dlmsim::fuzz::ExpectValueOrInputError([&] {
    const dlmsim::batch::Plan plan = dlmsim::batch::ExpandPlan({path}, overrides);
    CheckRoundTrip(plan);
  });
  return 0;
}
