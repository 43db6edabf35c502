// Helpers for the batch tests: run the dlmsim binary under a guard, read files, and compare
// aggregates with the wall times left out.
#ifndef DLMSIM_TESTS_BATCH_BATCH_TEST_UTIL_H_
#define DLMSIM_TESTS_BATCH_BATCH_TEST_UTIL_H_

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace dlmsim::batch_test {

inline const std::string kBinary = DLMSIM_BINARY;
inline const std::string kSourceDir = DLMSIM_SOURCE_DIR;
inline const std::string kStationKeeping = kSourceDir + "/scenarios/station_keeping.yaml";

inline std::string ReadAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

inline void WriteText(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

// A child process running dlmsim with `args`; stdout and stderr go to files.
class Proc {
 public:
  Proc(const std::vector<std::string>& args, const std::string& dir,
       const std::vector<std::pair<std::string, std::string>>& env = {}) {
    static int counter = 0;
    const std::string tag = dir + "/proc" + std::to_string(counter++);
    out_path_ = tag + ".out";
    err_path_ = tag + ".err";
    std::vector<std::string> all = {kBinary};
    all.insert(all.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (auto& a : all) argv.push_back(a.data());
    argv.push_back(nullptr);
    start_ = std::chrono::steady_clock::now();
    pid_ = ::fork();
    if (pid_ == 0) {
      for (const auto& [k, v] : env) ::setenv(k.c_str(), v.c_str(), 1);
      ::setpgid(0, 0);
      const int in = ::open("/dev/null", O_RDONLY);
      const int out = ::open(out_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      const int err = ::open(err_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      ::dup2(in, 0);
      ::dup2(out, 1);
      ::dup2(err, 2);
      ::execv(kBinary.c_str(), argv.data());
      ::_exit(127);
    }
  }
  ~Proc() {
    if (pid_ > 0 && !done_) {
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, nullptr, 0);
    }
  }
  pid_t pid() const { return pid_; }
  void Signal(int sig) const { ::kill(pid_, sig); }
  // Waits up to `timeout_s`; returns the exit code, 128 + signal, or -1 on timeout (then killed).
  int Wait(double timeout_s = 60.0) {
    const auto deadline = start_ + std::chrono::duration<double>(timeout_s);
    int status = 0;
    while (true) {
      const pid_t r = ::waitpid(pid_, &status, WNOHANG);
      if (r == pid_) break;
      if (std::chrono::steady_clock::now() > deadline) {
        ::kill(pid_, SIGKILL);
        ::waitpid(pid_, &status, 0);
        done_ = true;
        return -1;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    done_ = true;
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  }
  std::string out() const { return ReadAll(out_path_); }
  std::string err() const { return ReadAll(err_path_); }

 private:
  pid_t pid_ = -1;
  bool done_ = false;
  std::string out_path_, err_path_;
  std::chrono::steady_clock::time_point start_;
};

struct Result {
  int code = -1;
  std::string out, err;
};

inline Result RunDlmsim(const std::vector<std::string>& args, const std::string& dir,
                        const std::vector<std::pair<std::string, std::string>>& env = {}, double timeout_s = 50.0) {
  Proc p(args, dir, env);
  Result r;
  r.code = p.Wait(timeout_s);
  r.out = p.out();
  r.err = p.err();
  return r;
}

// The JSON with every "wall_time_s" key removed (wall times differ between runs).
inline nlohmann::ordered_json WithoutWallTimes(nlohmann::ordered_json j) {
  if (j.is_object()) {
    j.erase("wall_time_s");
    for (auto& [k, v] : j.items()) v = WithoutWallTimes(v);
  } else if (j.is_array()) {
    for (auto& v : j) v = WithoutWallTimes(v);
  }
  return j;
}

inline nlohmann::ordered_json ReadJson(const std::string& path) {
  return nlohmann::ordered_json::parse(ReadAll(path), nullptr, false);
}

// CSV rows split into cells (RFC 4180 quoting).
inline std::vector<std::vector<std::string>> ParseCsv(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> row;
  std::string cell;
  bool quoted = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') {
        cell += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        cell += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      row.push_back(cell);
      cell.clear();
    } else if (c == '\n') {
      row.push_back(cell);
      rows.push_back(row);
      row.clear();
      cell.clear();
    } else {
      cell += c;
    }
  }
  return rows;
}

// batch.csv without its wall_time_s column.
inline std::vector<std::vector<std::string>> CsvWithoutWallTime(const std::string& path) {
  auto rows = ParseCsv(ReadAll(path));
  if (rows.empty()) return rows;
  std::size_t col = rows[0].size();
  for (std::size_t i = 0; i < rows[0].size(); ++i) {
    if (rows[0][i] == "wall_time_s") col = i;
  }
  for (auto& r : rows) {
    if (col < r.size()) r.erase(r.begin() + static_cast<long>(col));
  }
  return rows;
}

// Run directories (not hidden) under `dir`.
inline std::vector<std::string> RunDirs(const std::string& dir) {
  std::vector<std::string> out;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (e.is_directory() && name[0] != '.') out.push_back(e.path().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace dlmsim::batch_test

#endif  // DLMSIM_TESTS_BATCH_BATCH_TEST_UTIL_H_
