// Error kinds that map onto the command line's exit codes (docs/design.md, "Run outputs").
#ifndef DLMSIM_CORE_ERROR_H_
#define DLMSIM_CORE_ERROR_H_

#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>

namespace dlmsim {

inline constexpr int kExitPass = 0;
inline constexpr int kExitFail = 1;
inline constexpr int kExitInput = 2;
inline constexpr int kExitRuntime = 3;

std::string Printable(std::string_view text, std::size_t max_bytes);

// Bad input from outside (file, key, value, model): one line naming the place; exit 2. The
// message goes through Printable, so a file name or value with a control byte in it that a
// message repeats without it (say a path with a newline) cannot break the line; text that was
// already Printable is unchanged.
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& what) : std::runtime_error(Printable(what, std::string_view::npos)) {}
};

// Outside text (a key, a value, a CSV field) as an error message shows it: control bytes
// (C0, DEL, C1, U+2028/U+2029) and bytes that are not UTF-8 written as \xNN, so the message
// stays one line whatever the input held; text longer than `max_bytes` is cut on a character
// boundary and ends in "...". Every InputError that repeats outside text goes through this.
std::string Printable(std::string_view text, std::size_t max_bytes = std::string_view::npos);
// Printable(text) in single quotes: 'text'.
std::string Quoted(std::string_view text, std::size_t max_bytes = std::string_view::npos);

// A run that could not continue (divergence, simulator failure): exit 3.
class RuntimeError : public std::runtime_error {
 public:
  explicit RuntimeError(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace dlmsim

#endif  // DLMSIM_CORE_ERROR_H_
