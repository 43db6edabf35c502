// The run list of a batch (issue 7): the command line's scenarios and batch files expanded
// into numbered runs, each a scenario file plus `--set` overrides, with a stable readable id.
//
// A batch file is YAML with these top-level keys (all optional but one source of scenarios):
//   name:       batch name (letters, digits, '_', '-', '.'; default: the file's stem)
//   scenarios:  [scenario files]       relative to the batch file's directory
//   set:        {key: value}           overrides for every run (nested sections allowed)
//   runs:       [{scenario: FILE, set: {key: value}}]   explicit variants (both keys optional)
//   grid:       {key: [values]}        cartesian product, the last key varying fastest
//   seeds:      N (seeds 1..N) or [seed, ...]
//   group_by:   key or [keys]          success-rate table groups ("scenario", "seed" or an override key)
//   timeout_s:  per-run wall timeout
// Expansion order: runs entry, then scenario, then grid point, then seed. Overrides apply in the
// order set < runs[].set < grid < seed < command-line --set, the later winning.
#ifndef DLMSIM_BATCH_PLAN_H_
#define DLMSIM_BATCH_PLAN_H_

#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

namespace dlmsim::batch {

using Json = nlohmann::ordered_json;

struct RunSpec {
  int index = 0;                                           // position in the expanded list (over all shards)
  std::string id;                                          // <scenario>-<index>-<hash of the overrides>
  std::string scenario;                                    // scenario name (ScenarioName)
  std::string scenario_file;                               // path handed to the worker
  std::vector<std::string> overrides;                      // "key=value", applied in order
  std::vector<std::pair<std::string, std::string>> group;  // group_by key -> value
};

struct Plan {
  std::string name = "batch";
  std::vector<std::string> group_by;  // empty: group by scenario
  double timeout_s = 0.0;             // from the batch files (0: none given)
  std::vector<RunSpec> runs;
};

// Expands SCENARIOS... (scenario files and batch files, in order) with the command line's
// overrides appended to every run, and validates every run by loading its scenario. Throws
// InputError naming the file, line and key.
Plan ExpandPlan(const std::vector<std::string>& inputs, const std::vector<std::string>& cli_overrides);

// True when `path` ends in .yaml/.yml and its top level has `runs:`, `grid:` or `scenarios:`.
// Throws InputError when such a file cannot be read or parsed.
bool IsBatchFile(const std::string& path);

struct Shard {
  int index = 0;
  int count = 1;
};

// Parses "i/N" (0 <= i < N); throws InputError naming --shard.
Shard ParseShard(const std::string& text);

// The i-th of N round-robin slices (run index % N == i), in index order.
std::vector<RunSpec> SelectShard(const std::vector<RunSpec>& runs, const Shard& shard);

// 8 hex digits of FNV-1a over the overrides, one per line.
std::string OverridesHash(const std::vector<std::string>& overrides);

// "<scenario>-<index, zero-padded to `width`>-<OverridesHash>".
std::string MakeRunId(const std::string& scenario, int index, int width, const std::vector<std::string>& overrides);

// plan.json: the full run list, so shards can be merged and checked against each other.
Json PlanToJson(const Plan& plan);
Plan PlanFromJson(const Json& j, const std::string& file);  // throws InputError naming `file`

}  // namespace dlmsim::batch

#endif  // DLMSIM_BATCH_PLAN_H_
