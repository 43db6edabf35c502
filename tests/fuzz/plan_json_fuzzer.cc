// Fuzzes plan.json as `dlmsim batch merge` and `--resume` read it from a shard's output
// directory: JSON text (not valid JSON is an InputError there), then PlanFromJson.
#include <cstddef>
#include <cstdint>
#include <string>

#include "batch/plan.h"
#include "core/error.h"
#include "fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  dlmsim::fuzz::ExpectValueOrInputError([&] {
    const dlmsim::batch::Json j = dlmsim::batch::Json::parse(text, nullptr, /*allow_exceptions=*/false);
    if (j.is_discarded()) throw dlmsim::InputError("plan.json: not valid JSON");
    const dlmsim::batch::Plan plan = dlmsim::batch::PlanFromJson(j, "plan.json");
    (void)dlmsim::batch::SelectShard(plan.runs, {0, 2});
  });
  return 0;
}
