// Error kinds that map onto the command line's exit codes (DESIGN.md §5).
#ifndef DLMSIM_CORE_ERROR_H_
#define DLMSIM_CORE_ERROR_H_

#include <stdexcept>
#include <string>

namespace dlmsim {

inline constexpr int kExitPass = 0;
inline constexpr int kExitFail = 1;
inline constexpr int kExitInput = 2;
inline constexpr int kExitRuntime = 3;

// Bad input from outside (file, key, value, model): one line naming the place; exit 2.
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& what) : std::runtime_error(what) {}
};

// A run that could not continue (divergence, simulator failure): exit 3.
class RuntimeError : public std::runtime_error {
 public:
  explicit RuntimeError(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace dlmsim

#endif  // DLMSIM_CORE_ERROR_H_
