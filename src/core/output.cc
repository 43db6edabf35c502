#include "core/output.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <memory>

#include "core/error.h"

namespace dlmsim {

namespace {

// write(2) until done; 0 or the errno that stopped it.
int WriteAll(int fd, const char* data, std::size_t n) {
  std::size_t done = 0;
  while (done < n) {
    const ssize_t k = ::write(fd, data + done, n - done);
    if (k < 0) {
      if (errno == EINTR) continue;
      return errno;
    }
    done += static_cast<std::size_t>(k);
  }
  return 0;
}

[[noreturn]] void ThrowWriteError(const std::string& what, int err) {
  const std::string msg = what + " (" + std::strerror(err) + ")";
  if (IsStorageError(err)) throw RuntimeError(msg);
  throw InputError(msg);
}

constexpr std::size_t kCopyChunk = std::size_t{1} << 20;

}  // namespace

bool IsStorageError(int err) { return err == ENOSPC || err == EDQUOT || err == EIO || err == EFBIG; }

std::string WriteFileToTemp(const std::string& path, const std::string& content) {
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) ThrowWriteError(path + ": cannot write", errno);
  int err = WriteAll(fd, content.data(), content.size());
  if (err == 0 && ::fsync(fd) != 0 && errno != EINVAL) err = errno;
  if (::close(fd) != 0 && err == 0 && errno != EINTR) err = errno;
  if (err != 0) {
    ::unlink(tmp.c_str());
    // A full disk is the run's trouble (exit 3), not its input's.
    ThrowWriteError(path + ": write failed", err);
  }
  return tmp;
}

std::string CopyFileToTemp(const std::string& source, const std::string& path) {
  const int in = ::open(source.c_str(), O_RDONLY | O_CLOEXEC);
  if (in < 0) throw RuntimeError(source + ": cannot read it to copy it (" + std::strerror(errno) + ")");
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) {
    const int err = errno;
    ::close(in);
    ThrowWriteError(path + ": cannot write", err);
  }
  int read_err = 0, err = 0;
  const auto buf = std::make_unique<char[]>(kCopyChunk);
  while (err == 0) {
    const ssize_t n = ::read(in, buf.get(), kCopyChunk);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) read_err = errno;
    if (n <= 0) break;
    err = WriteAll(fd, buf.get(), static_cast<std::size_t>(n));
  }
  ::close(in);
  if (err == 0 && read_err == 0 && ::fsync(fd) != 0 && errno != EINVAL) err = errno;
  if (::close(fd) != 0 && err == 0 && errno != EINTR) err = errno;
  if (err != 0 || read_err != 0) ::unlink(tmp.c_str());
  if (read_err != 0) throw RuntimeError(source + ": cannot read it to copy it (" + std::strerror(read_err) + ")");
  if (err != 0) ThrowWriteError(path + ": write failed", err);
  return tmp;
}

void RenameIntoPlace(const std::string& tmp, const std::string& path) {
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    ThrowWriteError(path + ": cannot rename into place", err);
  }
}

void WriteFileAtomic(const std::string& path, const std::string& content) {
  RenameIntoPlace(WriteFileToTemp(path, content), path);
}

StreamedFile::~StreamedFile() {
  if (fd_ >= 0) {
    Flush();
    ::close(fd_);
  }
}

void StreamedFile::Open(const std::string& final_path, std::size_t buffer_bytes) {
  final_ = final_path;
  partial_ = final_path + kPartialSuffix;
  fd_ = ::open(partial_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0) ThrowWriteError(partial_ + ": cannot write", errno);
  buf_ = std::make_unique<char[]>(buffer_bytes);
  cap_ = buffer_bytes;
  used_ = 0;
  errno_ = 0;
}

void StreamedFile::Fail(int err) {
  if (errno_ == 0) errno_ = err;
}

void StreamedFile::Write(const void* data, std::size_t n) {
  if (errno_ != 0 || fd_ < 0) return;
  const char* p = static_cast<const char*>(data);
  if (n > room()) Flush();
  if (n > room()) {  // larger than the whole buffer: straight through
    if (const int err = WriteAll(fd_, p, n)) Fail(err);
    return;
  }
  std::memcpy(buf_.get() + used_, p, n);
  used_ += n;
}

void StreamedFile::Flush() {
  if (fd_ < 0 || used_ == 0) return;
  if (errno_ == 0) {
    if (const int err = WriteAll(fd_, buf_.get(), used_)) Fail(err);
  }
  used_ = 0;
}

void StreamedFile::WriteAt(std::uint64_t offset, const void* data, std::size_t n) {
  if (errno_ != 0 || fd_ < 0) return;
  std::size_t done = 0;
  while (done < n) {
    const ssize_t k = ::pwrite(fd_, static_cast<const char*>(data) + done, n - done, static_cast<off_t>(offset + done));
    if (k < 0) {
      if (errno == EINTR) continue;
      Fail(errno);
      return;
    }
    done += static_cast<std::size_t>(k);
  }
}

std::string StreamedFile::error() const {
  return errno_ == 0 ? std::string() : final_ + ": write failed (" + std::strerror(errno_) + ")";
}

void StreamedFile::Seal() {
  Flush();
  if (fd_ >= 0) {
    if (errno_ == 0 && ::fsync(fd_) != 0 && errno != EINVAL) Fail(errno);
    if (::close(fd_) != 0 && errno_ == 0 && errno != EINTR) Fail(errno);
    fd_ = -1;
  }
  if (errno_ != 0) throw RuntimeError(error());
}

void StreamedFile::Commit() {
  if (partial_.empty()) return;  // never opened, or already in place
  Seal();
  if (std::rename(partial_.c_str(), final_.c_str()) != 0) {
    ThrowWriteError(final_ + ": cannot rename into place", errno);
  }
  partial_.clear();
}

void StreamedFile::Discard() {
  if (fd_ >= 0) {
    ::close(fd_);
    fd_ = -1;
  }
  used_ = 0;
  if (!partial_.empty()) ::unlink(partial_.c_str());
  partial_.clear();  // nothing left to commit
}

void EnsureWritableDir(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw InputError(dir + ": cannot create output directory (" + ec.message() + ")");
  if (!std::filesystem::is_directory(dir)) throw InputError(dir + ": output path is not a directory");
  // Probe by writing: access(W_OK) says yes to root even on a read-only mount.
  const std::string probe = dir + "/.write-probe." + std::to_string(::getpid());
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw InputError(dir + ": output directory is not writable (" + std::strerror(errno) + ")");
  ::close(fd);
  ::unlink(probe.c_str());
}

std::string UtcStamp() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char buf[32];
  std::strftime(buf, sizeof(buf), "%Y%m%dT%H%M%SZ", &tm);
  return buf;
}

}  // namespace dlmsim
