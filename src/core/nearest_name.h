// "Did you mean": the valid names closest to a mistyped one, for input errors.
#ifndef DLMSIM_CORE_NEAREST_NAME_H_
#define DLMSIM_CORE_NEAREST_NAME_H_

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace dlmsim {

// Levenshtein distance counting an adjacent transposition as one edit (optimal string
// alignment): "sed" → "seed" 1, "gian" → "gain" 1, "mas_kg" → "mass_kg" 1.
std::size_t EditDistance(std::string_view a, std::string_view b);

// The candidates at the smallest edit distance from `name`, if that distance is at most a
// third of the name's length (at least 1): a typo, not a different word. In candidate order.
std::vector<std::string> NearestNames(std::string_view name, const std::vector<std::string>& candidates);

// "; did you mean 'seed'?", "; did you mean 'gain' or 'gait'?", or "" when no name is near.
std::string DidYouMean(std::string_view name, const std::vector<std::string>& candidates);

}  // namespace dlmsim

#endif  // DLMSIM_CORE_NEAREST_NAME_H_
