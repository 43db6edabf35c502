#include "pilot/trace.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <system_error>

#include "core/error.h"
#include "core/output.h"
#include "core/utf8.h"

namespace dlmsim::pilot {
namespace {

constexpr int kColT = 0, kColThetaH = 1, kColDthetaH = 2, kColPhiH = 3, kColDphiH = 4, kColMzH = 5;
constexpr int kColArm0 = 6;  // ql0..ql3, qr0..qr3
constexpr int kColUs = 14, kColUy = 15, kColUa = 16, kColUfb = 17, kColFresh = 18;

std::string HeaderHint() {
  return " (the header must be exactly: " + std::string(kTraceHeader) + "; or, the original format without u_fb " +
         "and fresh: " + std::string(kTraceHeaderV1) + ")";
}

// A token as a message shows it (core/error.h): control bytes escaped and long tokens cut, so
// the message stays one readable line.
constexpr std::size_t kMaxShown = 40;
std::string Shown(std::string_view s) { return Printable(s, kMaxShown); }
std::string Quoted(std::string_view s) { return dlmsim::Quoted(s, kMaxShown); }

// Shortest text that reads back as the same double.
std::string Exact(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof(buf), v);
  return std::string(buf, r.ptr);
}

std::string Rounded(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.5g", v);
  return buf;
}

std::string ColumnName(std::size_t index, int columns = kTraceColumnCount) { return TraceColumnName(index, columns); }

[[noreturn]] void Fail(const std::string& source, std::size_t line, std::string_view column, const std::string& what) {
  throw InputError(source + ":" + std::to_string(line) + ": column " + std::string(column) + ": " + what);
}

// Throws at the first NUL byte or invalid UTF-8 sequence (overlong forms, surrogates and
// code points beyond U+10FFFF included) of one line (its CR included, no LF), naming the line
// and the column the byte falls in. A LF never lies inside a valid sequence, so checking line
// by line finds what checking the whole text would.
void CheckLineBytes(std::string_view line, std::size_t number, const std::string& source) {
  for (std::size_t i = 0; i < line.size();) {
    const char* what = line[i] == '\0' ? "NUL byte (not a text file)" : nullptr;
    const std::size_t n = what ? 0 : Utf8SequenceLength(line, i);
    if (n == 0) {
      const auto commas = std::count(line.begin(), line.begin() + static_cast<std::ptrdiff_t>(i), ',');
      Fail(source, number, ColumnName(static_cast<std::size_t>(commas)), what ? what : "not valid UTF-8");
    }
    i += n;
  }
}

// Names the first column that makes the header differ from the format it is closest to:
// the current one when it names u_fb or fresh, else the original. Returns the column count.
int CheckHeader(std::string_view header, const std::string& source) {
  if (header == kTraceHeader) return kTraceColumnCount;
  if (header == kTraceHeaderV1) return kTraceV1ColumnCount;
  std::vector<std::string_view> f;
  for (std::size_t pos = 0;;) {
    const std::size_t comma = header.find(',', pos);
    f.push_back(header.substr(pos, comma == std::string_view::npos ? std::string_view::npos : comma - pos));
    if (comma == std::string_view::npos) break;
    pos = comma + 1;
  }
  const auto in_header = [&](std::string_view name) { return std::find(f.begin(), f.end(), name) != f.end(); };
  const int columns = in_header("u_fb") || in_header("fresh") ? kTraceColumnCount : kTraceV1ColumnCount;
  const auto first = kTraceColumns.begin(), last = kTraceColumns.begin() + columns;
  const auto is_column = [&](std::string_view name) { return std::find(first, last, name) != last; };
  const std::size_t n = static_cast<std::size_t>(columns);
  for (std::size_t i = 0; i < std::max(f.size(), n); ++i) {
    if (i < f.size() && i < n && f[i] == kTraceColumns[i]) continue;
    const std::string shown = f.size() > i ? Quoted(f[i]) : "";
    const std::string name = f.size() > i && !f[i].empty() ? Shown(f[i]) : ColumnName(i, columns);
    if (i >= n) {
      Fail(source, 1, name,
           "extra column " + std::to_string(i + 1) + " " + shown + "; a trace has " + std::to_string(columns) +
               HeaderHint());
    }
    if (i >= f.size()) Fail(source, 1, kTraceColumns[i], "missing from the header" + HeaderHint());
    if (std::find(f.begin(), f.begin() + static_cast<std::ptrdiff_t>(i), f[i]) !=
        f.begin() + static_cast<std::ptrdiff_t>(i)) {
      Fail(source, 1, name, "appears twice in the header" + HeaderHint());
    }
    if (!in_header(kTraceColumns[i])) {
      const std::string found = is_column(f[i]) ? "" : " (found " + shown + " in its place)";
      Fail(source, 1, kTraceColumns[i], "missing from the header" + found + HeaderHint());
    }
    if (!is_column(f[i])) {
      Fail(source, 1, name, "not a trace column (extra column " + std::to_string(i + 1) + ")" + HeaderHint());
    }
    Fail(source, 1, kTraceColumns[i],
         "out of order (the header has " + shown + " at position " + std::to_string(i + 1) + ")" + HeaderHint());
  }
  return columns;  // not reached: a header differing from both formats differs somewhere
}

// What is wrong with one field, in the order a reader checks (RowError::column says which).
enum class FieldFault : std::uint8_t { kNone, kEmpty, kNotNumber, kOutOfDoubleRange, kNotFinite };

// The whole field must be one finite double in from_chars' syntax (which has no leading
// spaces or '+', and is locale-independent).
FieldFault ParseNumber(std::string_view field, double* v) {
  if (field.empty()) return FieldFault::kEmpty;
  const auto [end, ec] = std::from_chars(field.data(), field.data() + field.size(), *v);
  if (ec == std::errc::result_out_of_range) return FieldFault::kOutOfDoubleRange;
  if (ec != std::errc() || end != field.data() + field.size()) return FieldFault::kNotNumber;
  if (!std::isfinite(*v)) return FieldFault::kNotFinite;
  return FieldFault::kNone;
}

// The angle limit of a column (0: not an angle).
double AngleLimit(int column) {
  if (column == kColThetaH) return kTraceMaxThetaH;
  if (column == kColPhiH) return kTraceMaxPhiH;
  if (column >= kColArm0 && column < kColUs) return kTraceMaxArmQ;
  return 0.0;
}

bool IsFlagColumn(int column) { return column >= kColUs; }

std::string Bytes(std::uint64_t n) { return std::to_string(n) + " bytes"; }
std::string LimitText(std::uint64_t bytes) {
  if (bytes != 0 && bytes % (std::uint64_t{1} << 30) == 0) return std::to_string(bytes >> 30) + " GiB";
  if (bytes != 0 && bytes % (std::uint64_t{1} << 20) == 0) return std::to_string(bytes >> 20) + " MiB";
  return Bytes(bytes);
}

// Checks and parses a trace one line at a time, as ParseTrace and ReadTraceFile feed it: the
// text in memory or the file in pieces, with the same verdict and message for the same bytes.
class TraceParser {
 public:
  TraceParser(const std::string& source, const TraceLimits& limits, std::uint64_t total_bytes)
      : source_(source), limits_(limits), total_bytes_(total_bytes) {
    trace_.source = source;
  }

  // One line without its LF; `line` may end in CR.
  void Line(std::string_view line) {
    const std::size_t n = ++number_;
    bytes_ += line.size() + 1;
    if (line.size() > limits_.max_line_bytes) {
      Fail(source_, n, "t",
           "line of " + Bytes(line.size()) + "; a trace line is at most " + Bytes(limits_.max_line_bytes) +
               " (a row is about 270)");
    }
    if (n == 1 && line.starts_with("\xEF\xBB\xBF")) {
      Fail(source_, 1, "t", "the file starts with a UTF-8 byte-order mark; save it without one" + HeaderHint());
    }
    CheckLineBytes(line, n, source_);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (n == 1) {
      if (line.empty()) {
        blank_header_ = true;
      } else {
        columns_ = CheckHeader(line, source_);
      }
      return;
    }
    if (line.empty()) {
      if (first_blank_ == 0) first_blank_ = n;
      return;
    }
    if (blank_header_) Fail(source_, 1, "t", "line 1 is blank; it must be the header" + HeaderHint());
    // Blank lines may only end the file.
    if (first_blank_ != 0) Fail(source_, first_blank_, "t", "blank line inside the trace (rows must be contiguous)");
    if (trace_.samples.size() >= limits_.max_rows) {
      Fail(source_, n, "t",
           "more than " + std::to_string(limits_.max_rows) +
               " rows; a trace is limited to that (12 h at 200 Hz by default: it is held in memory while it is "
               "replayed)");
    }
    HmiSample s;
    bool fresh = true;
    if (const RowError e = ParseTraceRow(line, columns_, previous_t_, &s, &fresh)) {
      Fail(source_, n, TraceColumnName(static_cast<std::size_t>(e.column), columns_),
           DescribeRowError(e, columns_, previous_t_));
    }
    previous_t_ = s.time_s;
    s.seq = static_cast<std::uint32_t>(trace_.samples.size() + 1);
    trace_.samples.push_back(s);
    trace_.fresh.push_back(fresh ? 1 : 0);
    if (trace_.samples.size() == kEstimateAfterRows) Reserve();
  }

  Trace Finish() && {
    const std::string empty_hint = " (expected the header '" + std::string(kTraceHeader) + "' and at least one row)";
    if (number_ == 0 || blank_header_) Fail(source_, 1, "t", "empty file" + empty_hint);
    if (trace_.samples.empty()) {
      Fail(source_, 2, "t", "no data rows after the header (a trace needs at least one HMI sample)");
    }
    return std::move(trace_);
  }

 private:
  // The rows to come, from the bytes per row so far: one allocation instead of the doubling
  // vector's transient 1.5x for a long recording.
  static constexpr std::size_t kEstimateAfterRows = 1024;
  void Reserve() {
    const double per_row = static_cast<double>(bytes_) / static_cast<double>(number_);
    const double rows = 1.02 * static_cast<double>(total_bytes_) / per_row + 16.0;
    const auto want = static_cast<std::size_t>(std::min(rows, static_cast<double>(limits_.max_rows)));
    trace_.samples.reserve(want);
    trace_.fresh.reserve(want);
  }

  const std::string& source_;
  const TraceLimits limits_;
  const std::uint64_t total_bytes_;
  Trace trace_;
  std::size_t number_ = 0;  // 1-based number of the line last given
  std::uint64_t bytes_ = 0;
  int columns_ = kTraceColumnCount;
  bool blank_header_ = false;
  std::size_t first_blank_ = 0;  // line number of a blank line seen after the header
  double previous_t_ = std::nan("");
};

}  // namespace

std::string TraceColumnName(std::size_t index, int columns) {
  if (index < static_cast<std::size_t>(columns)) return std::string(kTraceColumns[index]);
  // Built by appending: GCC 12 misreads "literal" + std::string as an overlapping copy.
  std::string name = std::to_string(index + 1);
  name.insert(0, 1, '#');
  name += " (after ";
  name += kTraceColumns[static_cast<std::size_t>(columns) - 1];
  name += ")";
  return name;
}

RowError ParseTraceRow(std::string_view row, int columns, double previous_t_s, HmiSample* out, bool* fresh) {
  std::array<std::string_view, kTraceColumnCount> field;
  const std::size_t want = static_cast<std::size_t>(columns);
  std::size_t count = 0;
  for (std::size_t pos = 0;;) {
    const std::size_t comma = row.find(',', pos);
    if (count < want)
      field[count] = row.substr(pos, comma == std::string_view::npos ? std::string_view::npos : comma - pos);
    ++count;
    if (comma == std::string_view::npos) break;
    pos = comma + 1;
  }
  if (count != want) {
    RowError e{RowFault::kMalformed, count < want ? static_cast<int>(count) : columns - 1, {}, count};
    return e;
  }
  std::array<double, kTraceColumnCount> v{};
  for (int c = 0; c < columns; ++c) {
    const std::string_view f = field[static_cast<std::size_t>(c)];
    double& x = v[static_cast<std::size_t>(c)];
    switch (ParseNumber(f, &x)) {
      case FieldFault::kNone:
        break;
      case FieldFault::kEmpty:
      case FieldFault::kNotNumber:
        return RowError{RowFault::kMalformed, c, f, 0};
      case FieldFault::kOutOfDoubleRange:
      case FieldFault::kNotFinite:
        return RowError{RowFault::kNonFinite, c, f, 0};
    }
    if (c == kColT) {
      if (x < 0.0) return RowError{RowFault::kOutOfRange, c, f, 0};
      if (!std::isnan(previous_t_s) && !(x > previous_t_s)) return RowError{RowFault::kOutOfOrder, c, f, 0};
    } else if (const double limit = AngleLimit(c); limit > 0.0 && std::fabs(x) > limit) {
      return RowError{RowFault::kOutOfRange, c, f, 0};
    } else if (IsFlagColumn(c) && x != 0.0 && x != 1.0) {
      return RowError{RowFault::kOutOfRange, c, f, 0};
    }
  }
  out->time_s = v[kColT];
  out->theta_h_rad = v[kColThetaH];
  out->dtheta_h_rad_s = v[kColDthetaH];
  out->phi_h_rad = v[kColPhiH];
  out->dphi_h_rad_s = v[kColDphiH];
  out->mz_h_nm = v[kColMzH];
  for (int arm = 0; arm < kArms; ++arm) {
    for (int j = 0; j < kArmJoints; ++j) {
      out->arm_q_rad[static_cast<std::size_t>(arm)][static_cast<std::size_t>(j)] =
          v[static_cast<std::size_t>(kColArm0 + arm * kArmJoints + j)];
    }
  }
  out->u_s = v[kColUs] == 1.0 ? Mode::kD : Mode::kP;
  out->u_y = v[kColUy] == 1.0 ? Mode::kD : Mode::kP;
  out->u_a = v[kColUa] == 1.0 ? Mode::kD : Mode::kP;
  const bool extended = columns == kTraceColumnCount;
  out->u_fb = extended && v[kColUfb] == 1.0;
  *fresh = !extended || v[kColFresh] == 1.0;
  return RowError{};
}

std::string DescribeRowError(const RowError& e, int columns, double previous_t_s) {
  const std::string_view f = e.field;
  const std::string last(kTraceColumns[static_cast<std::size_t>(columns) - 1]);
  switch (e.fault) {
    case RowFault::kNone:
      return "no error";
    case RowFault::kMalformed: {
      if (e.fields != 0) {
        const std::string n = std::to_string(e.fields) + " fields, a trace row has " + std::to_string(columns);
        if (e.fields < static_cast<std::size_t>(columns)) return "missing (the row has " + n + ")";
        return "the row has " + n + " (extra fields after " + last + ")";
      }
      if (f.empty()) return "expected a number, got an empty field";
      return "expected a number, got " + Quoted(f);
    }
    case RowFault::kNonFinite: {
      double v = 0.0;
      if (ParseNumber(f, &v) == FieldFault::kOutOfDoubleRange) {
        return "expected a finite number, got " + Shown(f) + " (outside the range of a double)";
      }
      return "expected a finite number, got " + Shown(f);
    }
    case RowFault::kOutOfOrder:
      return "expected t > " + Exact(previous_t_s) + " (the previous row's; t is strictly increasing), got " + Shown(f);
    case RowFault::kOutOfRange:
      break;
  }
  if (e.column == kColT) return "expected a time >= 0 s, got " + Shown(f);
  if (const double limit = AngleLimit(e.column); limit > 0.0) {
    return "expected an angle within ±" + Rounded(limit) + " rad, got " + Shown(f);
  }
  if (e.column == kColUfb) return "expected 0 (feedback button off) or 1 (on), got " + Shown(f);
  if (e.column == kColFresh) return "expected 0 (no new sample at this tick) or 1 (a new sample), got " + Shown(f);
  return "expected 0 (P) or 1 (D), got " + Shown(f);
}

Trace ParseTrace(const std::string& text, const std::string& source, const TraceLimits& limits) {
  if (text.size() > limits.max_bytes) {
    throw InputError(source + ": trace is " + Bytes(text.size()) + "; trace files are limited to " +
                     LimitText(limits.max_bytes));
  }
  TraceParser parser(source, limits, text.size());
  const std::string_view all(text);
  for (std::size_t pos = 0; pos < all.size();) {
    std::size_t end = all.find('\n', pos);
    if (end == std::string_view::npos) end = all.size();
    parser.Line(all.substr(pos, end - pos));
    pos = end + 1;
  }
  return std::move(parser).Finish();
}

Trace ReadTraceFile(const std::string& path, const TraceLimits& limits) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (st.type() == fs::file_type::not_found) throw InputError(path + ": cannot open trace file (no such file)");
  if (!ec && !fs::is_regular_file(st)) throw InputError(path + ": not a regular file (expected a trace CSV file)");
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec) throw InputError(path + ": cannot open trace file (" + ec.message() + ")");
  // Checked before reading so a huge file costs nothing.
  if (size > limits.max_bytes) {
    throw InputError(path + ": file is " + Bytes(size) + "; trace files are limited to " + LimitText(limits.max_bytes));
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open trace file");
  // In pieces: memory holds the parsed rows, never the text (a recording of hours is GBs).
  TraceParser parser(path, limits, size);
  constexpr std::size_t kChunk = std::size_t{1} << 20;
  std::string buf;  // the unfinished line, then the next piece after it
  std::uintmax_t read = 0;
  while (in) {
    const std::size_t kept = buf.size();
    buf.resize(kept + kChunk);
    in.read(buf.data() + kept, static_cast<std::streamsize>(kChunk));
    const auto got = static_cast<std::size_t>(in.gcount());
    read += got;
    buf.resize(kept + got);
    std::size_t pos = 0;
    for (std::size_t end; (end = buf.find('\n', pos)) != std::string::npos; pos = end + 1) {
      parser.Line(std::string_view(buf).substr(pos, end - pos));
    }
    buf.erase(0, pos);
    // A line longer than the limit fails here, before the next piece is appended to it.
    if (buf.size() > limits.max_line_bytes) parser.Line(buf);
  }
  if (in.bad() || read != size) throw InputError(path + ": cannot read trace file");
  if (!buf.empty()) parser.Line(buf);
  return std::move(parser).Finish();
}

char* FormatTraceRow(const HmiSample& s, bool fresh, char* out) {
  // Same text as printf("%.17g") in the C locale, whatever the process locale is.
  auto number = [&out](double v) {
    out = std::to_chars(out, out + 25, v, std::chars_format::general, 17).ptr;
    *out++ = ',';
  };
  for (double v : {s.time_s, s.theta_h_rad, s.dtheta_h_rad_s, s.phi_h_rad, s.dphi_h_rad_s, s.mz_h_nm}) number(v);
  for (const auto& arm : s.arm_q_rad) {
    for (double q : arm) number(q);
  }
  for (const bool on : {s.u_s == Mode::kD, s.u_y == Mode::kD, s.u_a == Mode::kD, s.u_fb}) {
    *out++ = on ? '1' : '0';
    *out++ = ',';
  }
  *out++ = fresh ? '1' : '0';
  *out++ = '\n';
  return out;
}

std::string FormatTrace(const std::vector<HmiSample>& samples, const std::vector<std::uint8_t>& fresh) {
  std::string out(kTraceHeader);
  out += '\n';
  out.reserve(out.size() + samples.size() * 200);
  char row[kMaxTraceRowBytes];
  for (std::size_t i = 0; i < samples.size(); ++i) {
    out.append(row, FormatTraceRow(samples[i], fresh.empty() || fresh[i] != 0, row));
  }
  return out;
}

void WriteTraceFile(const std::string& path, const std::vector<HmiSample>& samples,
                    const std::vector<std::uint8_t>& fresh) {
  WriteFileAtomic(path, FormatTrace(samples, fresh));
}

TraceReplay::TraceReplay(const Trace& trace) : TraceReplay(Trace(trace)) {}

TraceReplay::TraceReplay(Trace&& trace) : rows_(std::move(trace.samples)) {
  const std::string name = trace.source.empty() ? "trace" : trace.source;
  if (rows_.empty()) throw InputError(name + ": trace has no rows to replay");
  if (!trace.fresh.empty() && trace.fresh.size() != rows_.size()) {
    throw InputError(name + ": " + std::to_string(trace.fresh.size()) + " fresh flags for " +
                     std::to_string(rows_.size()) + " rows");
  }
  fresh_ = std::move(trace.fresh);
  if (fresh_.empty()) fresh_.assign(rows_.size(), 1);
  for (auto& f : fresh_) f = f != 0 ? 1 : 0;
  times_.reserve(rows_.size());
  for (std::size_t i = 0; i < rows_.size(); ++i) {
    const double t = rows_[i].time_s;
    if (!std::isfinite(t) || (i > 0 && !(t > times_.back()))) {
      throw InputError(name + ": row " + std::to_string(i + 1) +
                       ": column t: expected finite, strictly increasing times, got " + Exact(t));
    }
    times_.push_back(t);
  }
}

void TraceReplay::Sample(double t_s, HmiSample* out) const {
  // k: the latest row with t_k <= t; 0 before the first row (and for NaN, which compares false).
  std::size_t k = 0;
  if (t_s >= times_.front()) {
    k = static_cast<std::size_t>(std::upper_bound(times_.begin(), times_.end(), t_s) - times_.begin()) - 1;
  }
  const HmiSample& a = rows_[k];
  *out = a;  // triggers (and everything, when held) come from row k
  out->time_s = t_s;
  out->seq = static_cast<std::uint32_t>(k + 1);
  if (k + 1 >= rows_.size() || !(t_s > times_[k])) return;  // held, or exactly at a row

  const HmiSample& b = rows_[k + 1];
  const double w = (t_s - times_[k]) / (times_[k + 1] - times_[k]);
  out->theta_h_rad = std::lerp(a.theta_h_rad, b.theta_h_rad, w);
  out->dtheta_h_rad_s = std::lerp(a.dtheta_h_rad_s, b.dtheta_h_rad_s, w);
  out->phi_h_rad = std::lerp(a.phi_h_rad, b.phi_h_rad, w);
  out->dphi_h_rad_s = std::lerp(a.dphi_h_rad_s, b.dphi_h_rad_s, w);
  out->mz_h_nm = std::lerp(a.mz_h_nm, b.mz_h_nm, w);
  for (std::size_t arm = 0; arm < a.arm_q_rad.size(); ++arm) {
    for (std::size_t j = 0; j < a.arm_q_rad[arm].size(); ++j) {
      out->arm_q_rad[arm][j] = std::lerp(a.arm_q_rad[arm][j], b.arm_q_rad[arm][j], w);
    }
  }
}

bool TraceReplay::Fresh(double t_s) const {
  // j: the first row with t_j >= t, whose tick interval (t_{j-1}, t_j] holds t.
  const auto j = static_cast<std::size_t>(std::lower_bound(times_.begin(), times_.end(), t_s) - times_.begin());
  return fresh_[std::min(j, fresh_.size() - 1)] != 0;
}

}  // namespace dlmsim::pilot
