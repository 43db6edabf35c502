// Operator traces: exact round trips, every class of bad trace named by file, line and
// column, and replay semantics (interpolation, trigger steps, holds, seq).
#include "pilot/trace.h"

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <new>
#include <random>
#include <sstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "alloc_counter.h"
#include "core/error.h"
#include "scratch_dir.h"
#include "test_paths.h"

namespace dlmsim::pilot {
namespace {

using ::testing::HasSubstr;

std::uint64_t Bits(double v) {
  std::uint64_t b;
  std::memcpy(&b, &v, sizeof(b));
  return b;
}

void ExpectBitIdentical(const HmiSample& a, const HmiSample& b) {
  EXPECT_EQ(Bits(a.time_s), Bits(b.time_s));
  EXPECT_EQ(Bits(a.theta_h_rad), Bits(b.theta_h_rad));
  EXPECT_EQ(Bits(a.dtheta_h_rad_s), Bits(b.dtheta_h_rad_s));
  EXPECT_EQ(Bits(a.phi_h_rad), Bits(b.phi_h_rad));
  EXPECT_EQ(Bits(a.dphi_h_rad_s), Bits(b.dphi_h_rad_s));
  EXPECT_EQ(Bits(a.mz_h_nm), Bits(b.mz_h_nm));
  for (int arm = 0; arm < kArms; ++arm) {
    for (int j = 0; j < kArmJoints; ++j) EXPECT_EQ(Bits(a.arm_q_rad[arm][j]), Bits(b.arm_q_rad[arm][j]));
  }
  EXPECT_EQ(a.u_s, b.u_s);
  EXPECT_EQ(a.u_y, b.u_y);
  EXPECT_EQ(a.u_a, b.u_a);
  EXPECT_EQ(a.u_fb, b.u_fb);
}

// Random but valid samples at `rate_hz`, with awkward doubles mixed in.
std::vector<HmiSample> RandomSamples(int rows, double rate_hz, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::vector<HmiSample> out(static_cast<std::size_t>(rows));
  for (int i = 0; i < rows; ++i) {
    HmiSample& s = out[static_cast<std::size_t>(i)];
    s.time_s = i / rate_hz;
    s.theta_h_rad = kTraceMaxThetaH * unit(rng);
    s.dtheta_h_rad_s = 3.0 * unit(rng);
    s.phi_h_rad = std::numbers::pi / 3.0 * unit(rng);
    s.dphi_h_rad_s = 5.0 * unit(rng);
    s.mz_h_nm = 40.0 * unit(rng);
    for (auto& arm : s.arm_q_rad) {
      for (double& q : arm) q = std::numbers::pi * unit(rng);
    }
    s.u_s = rng() % 2 ? Mode::kD : Mode::kP;
    s.u_y = rng() % 2 ? Mode::kD : Mode::kP;
    s.u_a = rng() % 2 ? Mode::kD : Mode::kP;
    s.u_fb = rng() % 2 == 1;
  }
  return out;
}

class TraceTest : public ::testing::Test {
 protected:
  const std::string& Dir() const { return dir_.path(); }
  std::string Write(const std::string& text) { return dir_.Write("t" + std::to_string(n_++) + ".csv", text); }
  // The InputError message for `text` parsed as "x.csv".
  std::string Error(const std::string& text) {
    try {
      ParseTrace(text, "x.csv");
    } catch (const InputError& e) {
      const std::string what = e.what();
      EXPECT_EQ(what.find('\n'), std::string::npos) << "not one line: " << what;
      return what;
    }
    ADD_FAILURE() << "expected an InputError for:\n" << text;
    return "";
  }
  dlmsim::testing::ScratchDir dir_{"trace_test"};
  int n_ = 0;
};

// A valid three-row trace (lines 2–4) in the original 17-column format, or with v2 the
// current one; Good(c, tok) puts `tok` into column c of line 3.
std::vector<std::string> GoodRow(int i, bool v2 = false) {
  std::vector<std::string> f = {std::to_string(0.005 * i), "0.1", "0", "-0.2", "0", "1.5"};
  for (int j = 0; j < 8; ++j) f.push_back("0.25");
  f.insert(f.end(), {"0", "1", "0"});
  if (v2) f.insert(f.end(), {"1", "1"});
  return f;
}
std::string Join(const std::vector<std::string>& f) {
  std::string s;
  for (std::size_t i = 0; i < f.size(); ++i) s += (i ? "," : "") + f[i];
  return s;
}
std::string Good(int column = -1, const std::string& token = "", bool v2 = false) {
  std::string text = std::string(v2 ? kTraceHeader : kTraceHeaderV1) + "\n";
  for (int i = 0; i < 3; ++i) {
    std::vector<std::string> f = GoodRow(i, v2);
    if (i == 1 && column >= 0) f[static_cast<std::size_t>(column)] = token;
    text += Join(f) + "\n";
  }
  return text;
}
std::string ParseTraceError(const std::string& source, const std::string& text) {
  try {
    ParseTrace(text, source);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}
std::string ParseTraceError(const std::string& text, const TraceLimits& limits) {
  try {
    ParseTrace(text, "x.csv", limits);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}
std::string ReadError(const std::string& path, const TraceLimits& limits = {}) {
  try {
    ReadTraceFile(path, limits);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}
int Col(std::string_view name) {
  for (int c = 0; c < kTraceColumnCount; ++c) {
    if (kTraceColumns[static_cast<std::size_t>(c)] == name) return c;
  }
  ADD_FAILURE() << "no column " << name;
  return 0;
}

TEST_F(TraceTest, RoundTripIsBitIdentical) {
  std::vector<HmiSample> in = RandomSamples(500, 200.0, 7);
  // Doubles that a naive format would not bring back exactly.
  in[1].dtheta_h_rad_s = -0.0;
  in[2].dtheta_h_rad_s = std::numeric_limits<double>::denorm_min();
  in[3].mz_h_nm = 1e300;
  in[4].mz_h_nm = -std::numeric_limits<double>::min();
  in[5].phi_h_rad = kTraceMaxPhiH;
  in[6].theta_h_rad = -kTraceMaxThetaH;
  in[7].arm_q_rad[1][3] = std::numbers::pi;
  in[8].dphi_h_rad_s = 0.1 + 0.2;
  in[9].time_s = std::nextafter(in[10].time_s, 0.0);

  const Trace parsed = ParseTrace(FormatTrace(in), "mem");
  ASSERT_EQ(parsed.samples.size(), in.size());
  EXPECT_EQ(parsed.source, "mem");
  for (std::size_t i = 0; i < in.size(); ++i) {
    ExpectBitIdentical(in[i], parsed.samples[i]);
    EXPECT_EQ(parsed.samples[i].seq, i + 1);
  }

  const std::string path = Dir() + "/roundtrip.csv";
  WriteTraceFile(path, in);
  const Trace read = ReadTraceFile(path);
  ASSERT_EQ(read.samples.size(), in.size());
  EXPECT_EQ(read.source, path);
  for (std::size_t i = 0; i < in.size(); ++i) ExpectBitIdentical(in[i], read.samples[i]);
  EXPECT_EQ(FormatTrace(read.samples), FormatTrace(in));  // and the text is stable
}

// A file is read in 1 MiB pieces: rows across the pieces' seams, CRLF line ends and an error
// several pieces in come out as they do from the text in memory.
TEST_F(TraceTest, AFileReadInPiecesEqualsItsTextParsed) {
  const std::vector<HmiSample> in = RandomSamples(12000, 200.0, 7);  // about 3.3 MB
  std::string text = FormatTrace(in);
  ASSERT_GT(text.size(), std::size_t{3} << 20);
  for (const bool crlf : {false, true}) {
    std::string t = text;
    if (crlf) {
      for (std::size_t at = 0; (at = t.find('\n', at)) != std::string::npos; at += 2) t.insert(at, 1, '\r');
    }
    const Trace parsed = ParseTrace(t, "mem");
    const Trace read = ReadTraceFile(Write(t));
    ASSERT_EQ(read.samples.size(), in.size());
    // %.17g reads back to the same bits: the same text is the same rows.
    EXPECT_TRUE(FormatTrace(read.samples, read.fresh) == text) << (crlf ? "CRLF" : "LF");
    EXPECT_TRUE(FormatTrace(parsed.samples, parsed.fresh) == text) << (crlf ? "CRLF" : "LF");
    EXPECT_EQ(read.samples.back().seq, in.size());
  }
  // Row 10001 (line 10002) broken: named by its line, from the third piece.
  const std::size_t line_start = [&] {
    std::size_t at = 0;
    for (int n = 1; n < 10002; ++n) at = text.find('\n', at) + 1;
    return at;
  }();
  text.replace(line_start, text.find(',', line_start) - line_start, "x");
  ASSERT_GT(line_start, std::size_t{2} << 20);
  const std::string path = Write(text);
  EXPECT_THAT(ReadError(path), HasSubstr(path + ":10002: column t: expected a number, got 'x'"));
  EXPECT_THAT(ParseTraceError(text, TraceLimits{}), HasSubstr("x.csv:10002: column t: expected a number, got 'x'"));
}

TEST_F(TraceTest, FormatIsTheDocumentedCsv) {
  HmiSample s;
  s.time_s = 0.005;
  s.theta_h_rad = 0.1;
  s.u_y = Mode::kD;
  const std::string text = FormatTrace({s});
  EXPECT_EQ(text, std::string(kTraceHeader) +
                      "\n0.0050000000000000001,0.10000000000000001,0,0,0,0,0,0,0,0,0,0,0,0,0,1,0,0,1\n");
  s.u_fb = true;
  EXPECT_EQ(FormatTrace({s, s}, {1, 0}).substr(kTraceHeader.size() + 1),
            "0.0050000000000000001,0.10000000000000001,0,0,0,0,0,0,0,0,0,0,0,0,0,1,0,1,1\n"
            "0.0050000000000000001,0.10000000000000001,0,0,0,0,0,0,0,0,0,0,0,0,0,1,0,1,0\n");
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.17g", 0.005);
  EXPECT_THAT(text, HasSubstr(buf));
}

TEST_F(TraceTest, AcceptsLineEndingVariants) {
  const std::string lf = Good();
  std::string crlf;
  for (char c : lf) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
  const std::string no_final = lf.substr(0, lf.size() - 1);
  for (const std::string& text : {lf, crlf, no_final, lf + "\n", crlf + "\r\n", lf + "\n\n"}) {
    const Trace t = ParseTrace(text, "x.csv");
    ASSERT_EQ(t.samples.size(), 3u);
    EXPECT_DOUBLE_EQ(t.samples[2].time_s, 0.01);
    EXPECT_EQ(t.samples[1].u_y, Mode::kD);
    EXPECT_DOUBLE_EQ(t.samples[1].arm_q_rad[1][3], 0.25);
  }
  EXPECT_EQ(ParseTrace(Good(Col("u_s"), "1.0"), "x.csv").samples[1].u_s, Mode::kD);  // a number equal to 1
}

TEST_F(TraceTest, HeaderMustBeExact) {
  const std::string rows = "0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0\n";
  const auto header_with = [](const std::string& from, const std::string& to) {
    std::string h(kTraceHeader);
    h.replace(h.find(from), from.size(), to);
    return h + "\n";
  };
  struct Case {
    std::string header, column, what;
  };
  const std::vector<Case> cases = {
      {header_with(",phi_h,", ","), "column phi_h: ", "missing from the header"},
      {std::string(kTraceHeaderV1) + ",extra\n", "column extra: ", "extra column 18 'extra'; a trace has 17"},
      {std::string(kTraceHeaderV1) + ",\n", "column #18 (after u_a)", "extra column 18"},
      {std::string(kTraceHeader) + ",extra\n", "column extra: ", "extra column 20 'extra'; a trace has 19"},
      {std::string(kTraceHeader) + ",\n", "column #20 (after fresh)", "extra column 20"},
      {std::string(kTraceHeaderV1) + ",u_fb\n", "column fresh: ", "missing from the header"},
      {std::string(kTraceHeaderV1) + ",fresh\n", "column u_fb: ", "missing from the header"},
      {std::string(kTraceHeaderV1) + ",fresh,u_fb\n", "column u_fb: ", "out of order"},
      {header_with(",mz_h,", ",mz_h,foo,"), "column foo: ", "not a trace column"},
      {header_with("theta_h,", "theta,"), "column theta_h: ", "found 'theta' in its place"},
      {header_with(",dtheta_h,", ", dtheta_h,"), "column dtheta_h: ", "found ' dtheta_h'"},
      {header_with(",ql1,", ",ql0,"), "column ql0: ", "appears twice"},
      {header_with("u_s,u_y", "u_y,u_s"), "column u_s: ", "out of order"},
      {header_with(",u_a", ""), "column u_a: ", "missing from the header"},
      {"T,theta_h\n", "column t: ", "missing from the header"},
      {"\xEF\xBB\xBF" + std::string(kTraceHeader) + "\n", "column t: ", "byte-order mark"},
      {"\n" + std::string(kTraceHeader) + "\n", "column t: ", "line 1 is blank"},
  };
  for (const Case& c : cases) {
    const std::string e = Error(c.header + rows);
    EXPECT_THAT(e, HasSubstr("x.csv:1: ")) << c.header;
    EXPECT_THAT(e, HasSubstr(c.column)) << c.header;
    EXPECT_THAT(e, HasSubstr(c.what)) << c.header;
    EXPECT_THAT(e, HasSubstr(std::string(kTraceHeader))) << "the message shows the expected header";
    EXPECT_THAT(e, HasSubstr(std::string(kTraceHeaderV1))) << "... and the original one";
  }
}

TEST_F(TraceTest, BadRowsNameLineAndColumn) {
  struct Case {
    std::string column, token, what;
  };
  const std::vector<Case> cases = {
      {"theta_h", "abc", "expected a number, got 'abc'"},
      {"dtheta_h", "1.0x", "expected a number, got '1.0x'"},
      {"dtheta_h", " 1", "expected a number"},
      {"dphi_h", "+1", "expected a number"},
      {"mz_h", "", "got an empty field"},
      {"mz_h", "0x10", "expected a number"},
      {"mz_h", "nan", "expected a finite number, got nan"},
      {"dphi_h", "inf", "expected a finite number"},
      {"dtheta_h", "-Infinity", "expected a finite number"},
      {"mz_h", "1e999", "outside the range of a double"},
      {"qr0", "NaN", "expected a finite number"},
      {"t", "0", "expected t > 0 (the previous row's; t is strictly increasing), got 0"},
      {"t", "-0", "expected t > 0 (the previous row's"},
      {"phi_h", "1.5", "expected an angle within ±1.0472 rad, got 1.5"},
      {"phi_h", "-1.0473", "expected an angle within ±1.0472 rad"},
      {"theta_h", "0.61", "expected an angle within ±0.6 rad, got 0.61"},
      {"ql2", "3.2", "expected an angle within ±3.1416 rad, got 3.2"},
      {"qr3", "-3.1416", "expected an angle within ±3.1416 rad"},
      {"u_s", "0.5", "expected 0 (P) or 1 (D), got 0.5"},
      {"u_y", "2", "expected 0 (P) or 1 (D), got 2"},
      {"u_a", "-1", "expected 0 (P) or 1 (D)"},
      {"ql1", "\xFF", "not valid UTF-8"},
      {"ql1", "\xC0\xAF", "not valid UTF-8"},      // overlong '/'
      {"ql3", "\xED\xA0\x80", "not valid UTF-8"},  // a UTF-16 surrogate
      {"phi_h", std::string("0\0", 2), "NUL byte"},
      {"mz_h", "1\r5", "expected a number, got '1\\x0D5'"},  // control bytes shown escaped
  };
  // Both formats check their rows alike.
  for (const bool v2 : {false, true}) {
    for (const Case& c : cases) {
      const std::string e = Error(Good(Col(c.column), c.token, v2));
      EXPECT_THAT(e, HasSubstr("x.csv:3: column " + c.column + ": ")) << c.column << " = " << c.token;
      EXPECT_THAT(e, HasSubstr(c.what)) << c.column << " = " << c.token;
    }
  }
  const std::vector<Case> v2_cases = {
      {"u_fb", "2", "expected 0 (feedback button off) or 1 (on), got 2"},
      {"u_fb", "nan", "expected a finite number"},
      {"fresh", "0.5", "expected 0 (no new sample at this tick) or 1 (a new sample), got 0.5"},
      {"fresh", "", "got an empty field"},
  };
  for (const Case& c : v2_cases) {
    const std::string e = Error(Good(Col(c.column), c.token, true));
    EXPECT_THAT(e, HasSubstr("x.csv:3: column " + c.column + ": ")) << c.column << " = " << c.token;
    EXPECT_THAT(e, HasSubstr(c.what)) << c.column << " = " << c.token;
  }
  // The design's own example, verbatim.
  EXPECT_EQ(ParseTraceError("pilots/traces/x.csv", Good(Col("phi_h"), "1.5")),
            "pilots/traces/x.csv:3: column phi_h: expected an angle within ±1.0472 rad, got 1.5");
}

TEST_F(TraceTest, BadRowShapesAndFileLevelErrors) {
  const std::string h = std::string(kTraceHeaderV1) + "\n";
  const std::string row = Join(GoodRow(0)) + "\n";
  const std::string row1 = Join(GoodRow(1)) + "\n";
  std::vector<std::string> short_row = GoodRow(1);
  short_row.pop_back();
  std::vector<std::string> long_row = GoodRow(1);
  long_row.push_back("0");
  std::vector<std::string> negative = GoodRow(0);
  negative[0] = "-0.001";
  std::vector<std::string> backwards = GoodRow(0);
  backwards[0] = "0.001";
  const std::string huge_token(100, '9');

  struct Case {
    std::string text, where, what;
  };
  const std::vector<Case> cases = {
      {"", "x.csv:1: column t: ", "empty file"},
      {"\n", "x.csv:1: column t: ", "empty file"},
      {"\r\n\r\n", "x.csv:1: column t: ", "empty file"},
      {h, "x.csv:2: column t: ", "no data rows"},
      {h + "\n", "x.csv:2: column t: ", "no data rows"},
      {std::string(kTraceHeader), "x.csv:2: column t: ", "no data rows"},
      {std::string(kTraceHeader) + "\n" + Join(GoodRow(0)) + "\n",
       "x.csv:2: column u_fb: ", "missing (the row has 17 fields, a trace row has 19)"},
      {std::string(kTraceHeader) + "\n" + Join(GoodRow(0, true)) + ",0\n",
       "x.csv:2: column fresh: ", "the row has 20 fields, a trace row has 19 (extra fields after fresh)"},
      {h + row + Join(short_row) + "\n", "x.csv:3: column u_a: ", "missing (the row has 16 fields"},
      {h + row + "0.005\n", "x.csv:3: column theta_h: ", "the row has 1 fields"},
      {h + row + Join(long_row) + "\n", "x.csv:3: column u_a: ", "the row has 18 fields"},
      {h + row + Join(GoodRow(1)) + ",\n", "x.csv:3: column u_a: ", "extra fields after u_a"},
      {h + row + "\n" + row1, "x.csv:3: column t: ", "blank line inside the trace"},
      {h + row + row1 + Join(backwards) + "\n",
       "x.csv:4: column t: ", "expected t > 0.005 (the previous row's; t is strictly increasing), got 0.001"},
      {h + Join(negative) + "\n", "x.csv:2: column t: ", "expected a time >= 0 s, got -0.001"},
      {h + row + "0.005,0,0,0,0," + huge_token + "x,0,0,0,0,0,0,0,0,0,0,0\n", "x.csv:3: column mz_h: ", "..."},
      {h + "\xFF" + row, "x.csv:2: column t: ", "not valid UTF-8"},
      {h + row + std::string(Join(GoodRow(1))).replace(0, 1, std::string(1, '\0')), "x.csv:3: column t: ", "NUL byte"},
  };
  for (const Case& c : cases) {
    const std::string e = Error(c.text);
    EXPECT_THAT(e, HasSubstr(c.where)) << c.text;
    EXPECT_THAT(e, HasSubstr(c.what)) << c.text;
  }
  EXPECT_LT(Error(cases[15].text).size(), 200u) << "long tokens are cut in messages";

  // Over the byte limit (4 GiB): refused as a whole (there is no line to blame), by size,
  // before reading.
  const std::string big = Dir() + "/big.csv";
  { std::ofstream(big, std::ios::binary) << h; }
  const TraceLimits limits;
  std::filesystem::resize_file(big, limits.max_bytes + 1);  // sparse: costs no disk
  try {
    ReadTraceFile(big);
    ADD_FAILURE() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr(big + ": file is 4294967297 bytes"));
    EXPECT_THAT(e.what(), HasSubstr("limited to 4 GiB"));
  }
  std::filesystem::remove(big);
  // The same limits, small, in memory and in a file: the row that goes past is named.
  const TraceLimits small{.max_rows = 2, .max_bytes = 1000, .max_line_bytes = 120};
  EXPECT_THAT(ParseTraceError(Good(), small), HasSubstr("x.csv:4: column t: more than 2 rows"));
  const std::string three = Write(Good());
  EXPECT_THAT(ReadError(three, small), HasSubstr(three + ":4: column t: more than 2 rows"));
  EXPECT_THAT(ParseTraceError(Good() + std::string(1001 - Good().size(), '\n'), small),
              HasSubstr("x.csv: trace is 1001 bytes; trace files are limited to 1000 bytes"));
  const std::string long_line = h + std::string(200, '0') + "\n";
  EXPECT_THAT(ParseTraceError(long_line, small), HasSubstr("x.csv:2: column t: line of 200 bytes"));
  const std::string long_file = Write(long_line);
  EXPECT_THAT(ReadError(long_file, small), HasSubstr(long_file + ":2: column t: line of 200 bytes"));

  const std::string missing = Dir() + "/missing.csv";
  EXPECT_THROW(
      {
        try {
          ReadTraceFile(missing);
        } catch (const InputError& e) {
          EXPECT_THAT(e.what(), HasSubstr(missing + ": cannot open trace file"));
          throw;
        }
      },
      InputError);
  EXPECT_THROW(
      {
        try {
          ReadTraceFile(Dir());
        } catch (const InputError& e) {
          EXPECT_THAT(e.what(), HasSubstr("not a regular file"));
          throw;
        }
      },
      InputError);
  // A file's errors carry its path and line like the in-memory ones.
  const std::string path = Write(Good(Col("phi_h"), "1.5"));
  try {
    ReadTraceFile(path);
    ADD_FAILURE() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr(path + ":3: column phi_h: "));
  }
}

TEST_F(TraceTest, LimitsMatchTheHmiModel) {
  std::ifstream in(dlmsim::testing::SourceDir() + "/models/hmi.xml");
  ASSERT_TRUE(in) << "models/hmi.xml";
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string xml = ss.str();
  const auto upper = [&](const std::string& joint) {
    const std::size_t at = xml.find("name=\"" + joint + "\"");
    EXPECT_NE(at, std::string::npos) << joint;
    const std::size_t r = xml.find("range=\"", at);
    std::istringstream range(xml.substr(r + 7, xml.find('"', r + 7) - r - 7));
    double lo = 0, hi = 0;
    range >> lo >> hi;
    EXPECT_DOUBLE_EQ(lo, -hi) << joint;
    return hi;
  };
  EXPECT_DOUBLE_EQ(kTraceMaxThetaH, upper("hmi_pitch"));
  EXPECT_NEAR(kTraceMaxPhiH, upper("hmi_yaw"), 2e-9);
  EXPECT_GE(kTraceMaxPhiH, upper("hmi_yaw"));
}

// Rows at t = 1, 2, 4 with distinct values and triggers P, D, P (u_s) / D, D, P (u_a).
Trace ReplayTrace() {
  Trace t;
  t.source = "r.csv";
  const double times[] = {1.0, 2.0, 4.0};
  for (int i = 0; i < 3; ++i) {
    HmiSample s;
    s.time_s = times[i];
    s.theta_h_rad = 0.1 * i;
    s.dtheta_h_rad_s = -1.0 * i;
    s.phi_h_rad = 0.3 - 0.2 * i;
    s.dphi_h_rad_s = 2.0 * i;
    s.mz_h_nm = 10.0 * i;
    for (int arm = 0; arm < kArms; ++arm) {
      for (int j = 0; j < kArmJoints; ++j) s.arm_q_rad[arm][j] = 0.01 * (arm * 4 + j) * (i + 1);
    }
    s.u_s = i == 1 ? Mode::kD : Mode::kP;
    s.u_y = Mode::kP;
    s.u_a = i < 2 ? Mode::kD : Mode::kP;
    t.samples.push_back(s);
  }
  return t;
}

TEST_F(TraceTest, ReplayInterpolatesBetweenRows) {
  const Trace trace = ReplayTrace();
  const TraceReplay replay(trace);
  EXPECT_EQ(replay.end_time_s(), 4.0);
  EXPECT_EQ(replay.start_time_s(), 1.0);
  HmiSample s;
  replay.Sample(1.5, &s);  // mid-point of rows 0 and 1
  EXPECT_DOUBLE_EQ(s.time_s, 1.5);
  EXPECT_DOUBLE_EQ(s.theta_h_rad, 0.05);
  EXPECT_DOUBLE_EQ(s.dtheta_h_rad_s, -0.5);
  EXPECT_DOUBLE_EQ(s.phi_h_rad, 0.2);
  EXPECT_DOUBLE_EQ(s.dphi_h_rad_s, 1.0);
  EXPECT_DOUBLE_EQ(s.mz_h_nm, 5.0);
  EXPECT_DOUBLE_EQ(s.arm_q_rad[1][2], 0.06 * 1.5);
  replay.Sample(3.0, &s);  // mid-point of rows 1 and 2 (rows 2 s apart)
  EXPECT_DOUBLE_EQ(s.theta_h_rad, 0.15);
  EXPECT_DOUBLE_EQ(s.mz_h_nm, 15.0);
  EXPECT_DOUBLE_EQ(s.arm_q_rad[0][3], 0.03 * 2.5);
  replay.Sample(2.5, &s);  // a quarter of the way
  EXPECT_DOUBLE_EQ(s.mz_h_nm, 12.5);
  EXPECT_DOUBLE_EQ(s.phi_h_rad, 0.05);

  // At a row's time the row comes back exactly.
  for (std::size_t i = 0; i < 3; ++i) {
    replay.Sample(trace.samples[i].time_s, &s);
    ExpectBitIdentical(s, trace.samples[i]);
    EXPECT_EQ(s.seq, i + 1);
  }
}

TEST_F(TraceTest, ReplayHoldsBeforeAndAfter) {
  const Trace trace = ReplayTrace();
  const TraceReplay replay(trace);
  HmiSample s;
  for (double t : {-5.0, 0.0, 0.999, std::nan("")}) {
    replay.Sample(t, &s);
    HmiSample want = trace.samples[0];
    want.time_s = s.time_s;
    ExpectBitIdentical(s, want);
    EXPECT_EQ(s.seq, 1u);
  }
  for (double t : {4.0, 4.001, 100.0}) {
    replay.Sample(t, &s);
    HmiSample want = trace.samples[2];
    want.time_s = t;
    ExpectBitIdentical(s, want);
    EXPECT_EQ(s.seq, 3u);
  }
}

TEST_F(TraceTest, ReplayTriggersStepAtRowTimes) {
  const TraceReplay replay(ReplayTrace());
  HmiSample s;
  replay.Sample(std::nextafter(2.0, 0.0), &s);
  EXPECT_EQ(s.u_s, Mode::kP);
  EXPECT_EQ(s.seq, 1u);
  replay.Sample(2.0, &s);
  EXPECT_EQ(s.u_s, Mode::kD);
  EXPECT_EQ(s.seq, 2u);
  replay.Sample(std::nextafter(4.0, 0.0), &s);
  EXPECT_EQ(s.u_s, Mode::kD);
  EXPECT_EQ(s.u_a, Mode::kD);
  EXPECT_EQ(s.seq, 2u);
  EXPECT_NEAR(s.mz_h_nm, 20.0, 1e-12);  // the continuous fields are nearly at row 2 already
  replay.Sample(4.0, &s);
  EXPECT_EQ(s.u_s, Mode::kP);
  EXPECT_EQ(s.u_a, Mode::kP);
  EXPECT_EQ(s.seq, 3u);
}

TEST_F(TraceTest, ReplayDependsOnlyOnTimeAndDoesNotAllocate) {
  const Trace trace = ParseTrace(FormatTrace(RandomSamples(2001, 200.0, 3)), "mem");
  const TraceReplay replay(trace);
  // 1 kHz forwards, then backwards and jumping: each t gives what it gave the first time.
  std::vector<HmiSample> forward(10001);
  const long before = dlmsim::testing::Allocations();
  for (int i = 0; i <= 10000; ++i) replay.Sample(i * 0.001, &forward[static_cast<std::size_t>(i)]);
  const long after = dlmsim::testing::Allocations();
  EXPECT_EQ(after, before) << "Sample allocated";
  for (int i : {10000, 5000, 4999, 17, 9999, 0, 3333}) {
    HmiSample s;
    replay.Sample(i * 0.001, &s);
    ExpectBitIdentical(s, forward[static_cast<std::size_t>(i)]);
    EXPECT_EQ(s.seq, forward[static_cast<std::size_t>(i)].seq);
  }
  // seq steps by one per 200 Hz row when sampled at 1 kHz.
  for (int i = 1; i <= 10000; ++i) {
    const auto d = forward[static_cast<std::size_t>(i)].seq - forward[static_cast<std::size_t>(i - 1)].seq;
    ASSERT_LE(d, 1u) << i;
  }
  EXPECT_EQ(forward.back().seq, 2001u);
}

TEST_F(TraceTest, ReplayRejectsUnusableTraces) {
  EXPECT_THROW({ TraceReplay empty(Trace{{}, "e.csv", {}}); }, InputError);
  Trace t = ReplayTrace();
  t.samples[2].time_s = 2.0;
  try {
    TraceReplay replay(t);
    ADD_FAILURE() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("r.csv: row 3: column t"));
  }
}

TEST_F(TraceTest, TenSecondsAt200HzParsesQuickly) {
  const std::string text = FormatTrace(RandomSamples(2001, 200.0, 11));
  const auto t0 = std::chrono::steady_clock::now();
  const Trace trace = ParseTrace(text, "mem");
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(trace.samples.size(), 2001u);
  EXPECT_LT(ms, 100.0);
  RecordProperty("parse_ms", std::to_string(ms));
}

TEST_F(TraceTest, OriginalFormatReadsWithTheButtonOffAndEveryRowFresh) {
  const Trace t = ParseTrace(Good(), "x.csv");
  ASSERT_EQ(t.samples.size(), 3u);
  ASSERT_EQ(t.fresh.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_FALSE(t.samples[i].u_fb);
    EXPECT_TRUE(t.Fresh(i));
  }
  // Its values read as the current format's do.
  const Trace v2 = ParseTrace(Good(-1, "", true), "y.csv");
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_TRUE(v2.samples[i].u_fb);  // GoodRow's current-format rows have the button on
    HmiSample off = v2.samples[i];
    off.u_fb = false;
    ExpectBitIdentical(t.samples[i], off);
  }
}

TEST_F(TraceTest, ButtonAndFreshRoundTrip) {
  std::vector<HmiSample> in = RandomSamples(400, 200.0, 5);
  std::vector<std::uint8_t> fresh(in.size(), 1);
  for (std::size_t i = 10; i < 40; ++i) fresh[i] = 0;  // a 150 ms gap in the stream
  fresh[399] = 0;
  const Trace back = ParseTrace(FormatTrace(in, fresh), "mem");
  ASSERT_EQ(back.samples.size(), in.size());
  EXPECT_EQ(back.fresh, fresh);
  for (std::size_t i = 0; i < in.size(); ++i) ExpectBitIdentical(in[i], back.samples[i]);
  EXPECT_EQ(FormatTrace(back.samples, back.fresh), FormatTrace(in, fresh));
}

TEST_F(TraceTest, ReplayIsFreshExceptInTheTickIntervalOfAStaleRow) {
  // Rows at ticks 0, 5, 10, 15 ms; the 10 ms row is stale: nothing new arrived in (5, 10] ms.
  Trace t;
  t.source = "f.csv";
  for (int i = 0; i < 4; ++i) {
    HmiSample s;
    s.time_s = 0.005 * i;
    t.samples.push_back(s);
  }
  t.fresh = {1, 1, 0, 1};
  const TraceReplay replay(t);
  EXPECT_TRUE(replay.Fresh(-1.0));
  EXPECT_TRUE(replay.Fresh(0.0));
  EXPECT_TRUE(replay.Fresh(0.003));
  EXPECT_TRUE(replay.Fresh(0.005));
  EXPECT_FALSE(replay.Fresh(std::nextafter(0.005, 1.0)));
  EXPECT_FALSE(replay.Fresh(0.008));
  EXPECT_FALSE(replay.Fresh(0.010));
  EXPECT_TRUE(replay.Fresh(std::nextafter(0.010, 1.0)));
  EXPECT_TRUE(replay.Fresh(0.015));
  EXPECT_TRUE(replay.Fresh(1.0));  // after the last row: its flag
  t.fresh[3] = 0;
  EXPECT_FALSE(TraceReplay(t).Fresh(1.0));
  // The loop's operator says the same, step by step.
  TraceSource source(t);
  HmiSample s;
  EXPECT_TRUE(source.Sample(0.004, &s));
  EXPECT_FALSE(source.Sample(0.009, &s));
  t.fresh.pop_back();
  EXPECT_THROW(TraceReplay{t}, InputError);  // one flag per row, or none
}

TEST_F(TraceTest, RowParserClassifiesFaultsWithoutAllocating) {
  struct Case {
    std::string row;
    RowFault fault;
    std::string column;
  };
  const std::string ok = Join(GoodRow(1, true));
  const auto with = [&](std::string_view column, const std::string& token) {
    std::vector<std::string> f = GoodRow(1, true);
    f[static_cast<std::size_t>(Col(column))] = token;
    return Join(f);
  };
  const std::vector<Case> cases = {
      {ok, RowFault::kNone, "t"},
      {"", RowFault::kMalformed, "theta_h"},
      {ok + ",1", RowFault::kMalformed, "fresh"},
      {with("mz_h", "x"), RowFault::kMalformed, "mz_h"},
      {with("mz_h", ""), RowFault::kMalformed, "mz_h"},
      {with("qr1", "nan"), RowFault::kNonFinite, "qr1"},
      {with("qr1", "1e400"), RowFault::kNonFinite, "qr1"},
      {with("phi_h", "2"), RowFault::kOutOfRange, "phi_h"},
      {with("u_y", "3"), RowFault::kOutOfRange, "u_y"},
      {with("t", "-1"), RowFault::kOutOfRange, "t"},
      {with("t", "0.001"), RowFault::kOutOfOrder, "t"},
  };
  HmiSample s;
  bool fresh = false;
  for (const Case& c : cases) {
    const long before = dlmsim::testing::Allocations();
    const RowError e = ParseTraceRow(c.row, kTraceColumnCount, 0.002, &s, &fresh);
    EXPECT_EQ(dlmsim::testing::Allocations(), before) << c.row;
    EXPECT_EQ(e.fault, c.fault) << c.row;
    if (e) {
      EXPECT_EQ(TraceColumnName(static_cast<std::size_t>(e.column), kTraceColumnCount), c.column) << c.row;
    }
  }
  ASSERT_FALSE(ParseTraceRow(ok, kTraceColumnCount, std::nan(""), &s, &fresh));
  EXPECT_TRUE(s.u_fb);
  EXPECT_TRUE(fresh);
  EXPECT_DOUBLE_EQ(s.time_s, 0.005);
  ASSERT_FALSE(ParseTraceRow(Join(GoodRow(1)), kTraceV1ColumnCount, std::nan(""), &s, &fresh));
  EXPECT_FALSE(s.u_fb);
  EXPECT_TRUE(fresh);
}

}  // namespace
}  // namespace dlmsim::pilot
