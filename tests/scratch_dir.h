// A scratch directory of one's own. ctest runs every test case in its own process, two at a
// time, so a fixed path under the temp dir is shared by concurrent cases: one truncates a
// file while the other reads it. mkdtemp gives each fixture a name no one else holds.
#ifndef DLMSIM_TESTS_SCRATCH_DIR_H_
#define DLMSIM_TESTS_SCRATCH_DIR_H_

#include <stdlib.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

namespace dlmsim::testing {

class ScratchDir {
 public:
  // `tag` names the directory (tag_XXXXXX) so a kept one can be told apart.
  explicit ScratchDir(const std::string& tag) {
    const char* tmp = std::getenv("TMPDIR");
    std::string templ = std::string(tmp != nullptr && *tmp != '\0' ? tmp : "/tmp") + "/dlmsim-" + tag + "-XXXXXX";
    if (mkdtemp(templ.data()) == nullptr) {
      throw std::runtime_error("mkdtemp " + templ + ": " + std::strerror(errno));
    }
    path_ = std::filesystem::path(templ).lexically_normal().string();
  }
  ~ScratchDir() {
    if (keep_) return;
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;

  const std::string& path() const { return path_; }
  // `name` inside the directory.
  std::string operator/(const std::string& name) const { return path_ + "/" + name; }
  // Writes `text` to `name` (binary, so line counts are exact) and returns its path.
  std::string Write(const std::string& name, const std::string& text) const {
    const std::string p = *this / name;
    std::ofstream out(p, std::ios::binary);
    out << text;
    out.close();
    if (!out.good()) throw std::runtime_error("could not write " + p);
    return p;
  }
  // Leave the directory behind (for a failed test's evidence).
  void Keep() { keep_ = true; }

 private:
  std::string path_;
  bool keep_ = false;
};

}  // namespace dlmsim::testing

#endif  // DLMSIM_TESTS_SCRATCH_DIR_H_
