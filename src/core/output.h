// Output files: every file the project writes goes to a temporary name in the same
// directory and is renamed into place, so a reader never sees half a file.
#ifndef DLMSIM_CORE_OUTPUT_H_
#define DLMSIM_CORE_OUTPUT_H_

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

namespace dlmsim {

// Writes `content` to `path` atomically (temp + fsync + rename). Throws InputError when the
// directory is not writable, RuntimeError when the disk is full (or fails).
void WriteFileAtomic(const std::string& path, const std::string& content);
// The two halves of WriteFileAtomic, for a set of files that take their final names
// together: the temporary file written and synced (its name returned), then the rename.
std::string WriteFileToTemp(const std::string& path, const std::string& content);
// As WriteFileToTemp with the bytes of the file `source`, copied in pieces (a recorded trace
// can be GBs). A source that cannot be read is a RuntimeError naming it.
std::string CopyFileToTemp(const std::string& source, const std::string& path);
void RenameIntoPlace(const std::string& tmp, const std::string& path);

// A file written while a run goes on (log.csv, states.bin, a trace): bytes pass through a
// buffer allocated once in Open() and go to `<final>.partial`; Commit() renames that into
// place. Until then the final name holds whatever was there before (or nothing), so a
// reader never sees half a file under it; after a kill the .partial file is the record so
// far. Write() never allocates and never throws: a failed write (a full disk) marks the file
// failed, drops what follows, and error() says why, naming the final path.
class StreamedFile {
 public:
  static constexpr const char* kPartialSuffix = ".partial";

  StreamedFile() = default;
  ~StreamedFile();  // closes; a file not committed stays under its .partial name
  StreamedFile(const StreamedFile&) = delete;
  StreamedFile& operator=(const StreamedFile&) = delete;

  // Creates (truncates) `final_path`.partial. Throws InputError naming the file when it
  // cannot be created, RuntimeError when the disk is full.
  void Open(const std::string& final_path, std::size_t buffer_bytes);
  bool is_open() const { return fd_ >= 0; }
  void Write(const void* data, std::size_t n);
  std::size_t room() const { return cap_ - used_; }
  // Hands the buffer to the kernel (write(2); no fsync).
  void Flush();
  // Overwrites `n` bytes at `offset`, which must already be flushed (a header field).
  void WriteAt(std::uint64_t offset, const void* data, std::size_t n);
  bool failed() const { return errno_ != 0; }
  // "<final path>: write failed (<strerror>)", or "" while healthy.
  std::string error() const;
  // Flushes, fsyncs and closes; throws RuntimeError (naming the file) when a write failed
  // before or fails now. The file stays under its .partial name.
  void Seal();
  // Seals (when still open) and renames into place.
  void Commit();
  // Closes and removes the .partial file (a run that cannot keep its record); a Commit after
  // it does nothing.
  void Discard();
  const std::string& final_path() const { return final_; }

 private:
  void Fail(int err);
  std::string final_, partial_;
  int fd_ = -1;
  std::unique_ptr<char[]> buf_;
  std::size_t cap_ = 0, used_ = 0;
  int errno_ = 0;
};

// True when `err` (an errno) means the storage is exhausted or broken rather than the
// place being wrong: a run-time failure (exit 3), not bad input (exit 2).
bool IsStorageError(int err);

// Creates `dir` (and parents) and checks it is writable; throws InputError naming it.
void EnsureWritableDir(const std::string& dir);

// UTC timestamp for default output names, e.g. 20261213T183000Z.
std::string UtcStamp();

}  // namespace dlmsim

#endif  // DLMSIM_CORE_OUTPUT_H_
