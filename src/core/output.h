// Output files: every file the project writes goes to a temporary name in the same
// directory and is renamed into place, so a reader never sees half a file.
#ifndef DLMSIM_CORE_OUTPUT_H_
#define DLMSIM_CORE_OUTPUT_H_

#include <string>

namespace dlmsim {

// Writes `content` to `path` atomically (temp + fsync + rename). Throws InputError when the
// directory is not writable.
void WriteFileAtomic(const std::string& path, const std::string& content);

// Creates `dir` (and parents) and checks it is writable; throws InputError naming it.
void EnsureWritableDir(const std::string& dir);

// UTC timestamp for default output names, e.g. 20261213T183000Z.
std::string UtcStamp();

}  // namespace dlmsim

#endif  // DLMSIM_CORE_OUTPUT_H_
