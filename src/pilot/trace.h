// Operator traces (docs/design.md, "Trace CSV"; in full: pilots/traces/README.md): a recorded
// operator is a CSV file, one row per 200 Hz link tick, so any run's operator (scripted, live
// or a real HMI) can be saved and replayed to the same verdict.
//
//   t,theta_h,dtheta_h,phi_h,dphi_h,mz_h,ql0,ql1,ql2,ql3,qr0,qr1,qr2,qr3,u_s,u_y,u_a,u_fb,fresh
//
// SI units and radians; t strictly increasing; u_* is 0 (P) or 1 (D); arm angles are the
// exoskeleton joints in HmiSample order (yaw, roll, pitch, elbow), left then right; u_fb is
// the moment-feedback button (0 off, 1 on); fresh is 1 when a new sample went over the link
// at that tick and 0 when none did (the link held the last one: a stream that stopped).
// The original format, the first 17 columns (header ending in u_a), still reads: the button
// off and every row fresh. The reader is strict: anything it does not accept is an
// InputError whose one-line message names the file, the 1-based line and the column, e.g.
//   pilots/traces/x.csv:17: column phi_h: expected an angle within ±1.0472 rad, got 1.5
#ifndef DLMSIM_PILOT_TRACE_H_
#define DLMSIM_PILOT_TRACE_H_

#include <array>
#include <cstddef>
#include <cstdint>
#include <numbers>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/types.h"
#include "pilot/sample_source.h"

namespace dlmsim::pilot {

// The current format (what FormatTrace writes) and the original one, its first 17 columns.
inline constexpr int kTraceColumnCount = 19;
inline constexpr int kTraceV1ColumnCount = 17;
inline constexpr std::array<std::string_view, kTraceColumnCount> kTraceColumns = {
    "t",   "theta_h", "dtheta_h", "phi_h", "dphi_h", "mz_h", "ql0", "ql1",  "ql2",  "ql3",
    "qr0", "qr1",     "qr2",      "qr3",   "u_s",    "u_y",  "u_a", "u_fb", "fresh"};
inline constexpr std::string_view kTraceHeader =
    "t,theta_h,dtheta_h,phi_h,dphi_h,mz_h,ql0,ql1,ql2,ql3,qr0,qr1,qr2,qr3,u_s,u_y,u_a,u_fb,fresh";
inline constexpr std::string_view kTraceHeaderV1 =
    "t,theta_h,dtheta_h,phi_h,dphi_h,mz_h,ql0,ql1,ql2,ql3,qr0,qr1,qr2,qr3,u_s,u_y,u_a";

// What a reader accepts. A trace is held in memory while it is replayed, 129 bytes a row
// (TraceReplay), and read without its text: ReadTraceFile takes the file in 1 MiB pieces. The
// defaults bound that: 12 h of 200 Hz rows is 8.64 million rows, 1.1 GB replayed; a recorded
// row is about 270 bytes of text, so such a file is about 2.3 GB, within max_bytes.
struct TraceLimits {
  std::size_t max_rows = std::size_t{12} * 3600 * 200;
  std::uint64_t max_bytes = std::uint64_t{4} << 30;   // a file's is checked by size before reading
  std::size_t max_line_bytes = std::size_t{1} << 20;  // bounds the unfinished line a reader holds
};
// What the HMI can physically reach (models/hmi.xml: hmi_pitch range ±0.6, hmi_yaw ±π/3;
// trace_test checks these against the model). The yaw slack absorbs π/3 not being a double.
inline constexpr double kTraceMaxThetaH = 0.6;
inline constexpr double kTraceMaxPhiH = std::numbers::pi / 3.0 + 1e-9;
inline constexpr double kTraceMaxArmQ = std::numbers::pi;

struct Trace {
  // One per data row, in file order. time_s is the row's t; seq is the 1-based row index.
  std::vector<HmiSample> samples;
  std::string source;  // the file (or label) the trace came from, for messages
  // Per row: 1 when a new sample went over the link at that tick, 0 when none did. Empty
  // means every row is fresh (a hand-built trace); ParseTrace fills it for every row.
  std::vector<std::uint8_t> fresh;
  bool Fresh(std::size_t row) const { return fresh.empty() || fresh[row] != 0; }
};

// Why a row was refused, as a receiver of rows one at a time counts it (live/udp_hmi.h).
enum class RowFault : std::uint8_t {
  kNone = 0,
  kMalformed,   // wrong field count, an empty field, or text that is not a number
  kNonFinite,   // NaN, an infinity, or a number outside the range of a double
  kOutOfRange,  // t < 0, an angle beyond the HMI's reach, a 0/1 column that is neither
  kOutOfOrder,  // t not above the previous row's
};

// What ParseTraceRow found wrong: the fault, the column it lies in and its text (a view into
// the row). DescribeRowError turns it into the message ParseTrace gives.
struct RowError {
  RowFault fault = RowFault::kNone;
  int column = 0;
  std::string_view field;
  std::size_t fields = 0;  // the row's field count (set when that is what is wrong)
  explicit operator bool() const { return fault != RowFault::kNone; }
};

// Parses and checks one data row (no line end) of a trace with `columns` columns
// (kTraceColumnCount or kTraceV1ColumnCount) exactly as ParseTrace checks a file's rows,
// into *out (time_s = the row's t; seq untouched) and *fresh (true for a 17-column row).
// `previous_t_s` is the row before's t, or NaN for the first row. Does not allocate.
RowError ParseTraceRow(std::string_view row, int columns, double previous_t_s, HmiSample* out, bool* fresh);
// The part of the message after "column NAME: ", e.g. "expected an angle within ±0.6 rad, got 0.61".
std::string DescribeRowError(const RowError& e, int columns, double previous_t_s);
// The column's name as messages show it (a field past the last column: "#20 (after fresh)").
std::string TraceColumnName(std::size_t index, int columns);

// Reads and checks a trace file (see ParseTrace), in pieces; a missing, unreadable,
// non-regular or larger than limits.max_bytes file is an InputError naming it.
Trace ReadTraceFile(const std::string& path, const TraceLimits& limits = {});

// Parses trace text; `source` names it in error messages. Accepts LF or CRLF line ends, an
// optional final newline and blank lines after the last row (and nowhere else). Rejects:
// a header that is not exactly kTraceHeader or kTraceHeaderV1 (missing, extra, renamed,
// duplicated or reordered columns, each named), an empty or header-only text, rows without
// exactly the header's number of fields, numbers with anything but a full std::from_chars parse (no spaces, no '+'),
// NaN/infinite/out-of-double-range values, t < 0 or not strictly increasing, u_* other than
// 0 or 1, u_fb or fresh other than 0 or 1, |theta_h| > kTraceMaxThetaH, |phi_h| > kTraceMaxPhiH, |q| > kTraceMaxArmQ,
// NUL bytes, invalid UTF-8 (including a byte-order mark before the header), and anything past
// `limits`: text larger than max_bytes, more than max_rows rows, a line over max_line_bytes.
// Errors come in file order: the first line with something wrong is the one named.
Trace ParseTrace(const std::string& text, const std::string& source, const TraceLimits& limits = {});

// kTraceHeader plus one row per sample, LF line ends, doubles as "%.17g" (locale-independent,
// so ParseTrace gives back bit-identical values), u_*, u_fb and fresh as 0/1. `fresh` has one
// flag per sample, or is empty for all fresh. seq is not written. The writer does not check
// the rules above: what it is given is what a reader will judge.
std::string FormatTrace(const std::vector<HmiSample>& samples, const std::vector<std::uint8_t>& fresh = {});
// One row of FormatTrace, newline included, into `out` (room for kMaxTraceRowBytes);
// returns its end. Does not allocate (a trace is streamed while the run goes).
inline constexpr std::size_t kMaxTraceRowBytes = 14 * 25 + 5 * 2 + 8;
char* FormatTraceRow(const HmiSample& s, bool fresh, char* out);
// FormatTrace written atomically (dlmsim::WriteFileAtomic).
void WriteTraceFile(const std::string& path, const std::vector<HmiSample>& samples,
                    const std::vector<std::uint8_t>& fresh = {});

// Replays a trace as the HMI would measure it. With rows i = 0..n-1 at times t_i and
// k(t) = the latest row with t_k <= t (k = 0 when t < t_0, or t is NaN), Sample(t) gives:
//  * theta_h, dtheta_h, phi_h, dphi_h, mz_h and the eight arm angles: std::lerp between
//    rows k and k+1 at w = (t - t_k) / (t_{k+1} - t_k); exactly row k's values at t = t_k;
//    row 0's values for t <= t_0 and row n-1's for t >= t_{n-1} (held, no extrapolation);
//  * u_s, u_y, u_a, u_fb: row k's (a step at each row time, never interpolated);
//  * time_s = t (the query time);
//  * seq = k + 1: it changes exactly when the sampled row changes, so a receiver sees a
//    fresh sample once per row; it depends only on t (not on call history).
// Fresh(t) says whether the link had a new sample in the tick interval that t falls in:
// row j's flag for t in (t_{j-1}, t_j] (row 0's for t <= t_0, the last row's after it), so
// a stale row j stops the samples of the whole interval before it, as the live source did.
// Sample and Fresh are const, thread-safe and do not allocate (binary search over the row
// times), so t may go forwards, backwards or jump.
class TraceReplay {
 public:
  // Copies the rows. Throws InputError (naming trace.source) when the trace has no rows or
  // its times are not finite and strictly increasing (a hand-built Trace; ParseTrace's are).
  explicit TraceReplay(const Trace& trace);
  explicit TraceReplay(Trace&& trace);  // takes the rows over: a long recording is not held twice

  void Sample(double t_s, HmiSample* out) const;
  bool Fresh(double t_s) const;
  double start_time_s() const { return times_.front(); }
  double end_time_s() const { return times_.back(); }
  std::size_t rows() const { return rows_.size(); }

 private:
  std::vector<double> times_;  // the rows' t, contiguous for the search
  std::vector<HmiSample> rows_;
  std::vector<std::uint8_t> fresh_;  // per row (all 1 when the trace had none)
};

// A replayed trace as the loop's operator: a step is a fresh sample unless the row of its
// tick interval is stale (TraceReplay::Fresh), so the link sends what the recording sent.
class TraceSource final : public SampleSource {
 public:
  explicit TraceSource(const Trace& trace) : replay_(trace) {}
  explicit TraceSource(Trace&& trace) : replay_(std::move(trace)) {}
  bool Sample(double t_s, HmiSample* out) override {
    replay_.Sample(t_s, out);
    return replay_.Fresh(t_s);
  }

 private:
  TraceReplay replay_;
};

}  // namespace dlmsim::pilot

#endif  // DLMSIM_PILOT_TRACE_H_
