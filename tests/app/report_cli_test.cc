// `dlmsim report` without a browser (tests/report/report_browser_test.py loads the pages in
// Chromium): bad input is one line and exit 2; pages for hand-made run and batch
// directories show what the directory holds — a criterion's description or a dash, a log it
// cannot read, an errored run, a group that never ran, the Wilson interval of a rate — and
// the same run gives the same page, byte for byte.
#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "batch/batch_test_util.h"
#include "scratch_dir.h"

namespace {

namespace fs = std::filesystem;
using dlmsim::batch_test::ReadAll;
using dlmsim::batch_test::RunDlmsim;
using dlmsim::batch_test::WriteText;
using ::testing::HasSubstr;
using ::testing::Not;
using ::testing::StartsWith;

constexpr int kExitInput = 2;
constexpr double kGuardS = 120.0;  // python3 + matplotlib start-up and a few figures

int Lines(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }

// A log with the columns the run figures read: 2 s at 200 Hz, a switch to D at 1 s.
std::string SmallLog() {
  std::string log = "t,robot_x_m,robot_y_m,robot_yaw_rad,robot_pitch_rad,dx_m_s,u_s,u_y,haptic_force_n\n";
  for (int i = 0; i <= 400; ++i) {
    const double t = i / 200.0;
    log += std::to_string(t) + "," + std::to_string(0.1 * t) + ",0,0," + std::to_string(0.01 * t) + ",0.1," +
           (t >= 1.0 ? "1" : "0") + ",0," + std::to_string(5 * t) + "\n";
  }
  return log;
}

constexpr char kSummary[] = R"({
  "scenario": "hand_made", "verdict": "fail", "reason": "box_in_slot failed",
  "criteria": [
    {"name": "box_in_slot", "pass": false, "value": 0.12, "limit": 0.002, "unit": "m",
     "description": "worst distance of a box corner outside the bay", "reason": "a corner is 0.12 m out"},
    {"name": "robot_upright", "pass": true, "value": 0.1, "limit": 0.6, "unit": "rad"}],
  "metrics": {"completion_time_s": 12.5, "feedback_on_time_s": 0.5, "feedback_on_share": 0.25},
  "switches": [{"t": 1.0, "mapping": "s", "from": "P", "to": "D", "torque_before_nm": 0.1, "torque_after_nm": 0.2}],
  "feedback_button": [{"t": 1.25, "on": true}, {"t": 1.75, "on": false}],
  "sim_time_s": 2.0, "wall_time_s": 0.5, "seed": 1, "overrides": ["seed=1"]
})";

class ReportCli : public ::testing::Test {
 protected:
  std::string MakeRun(const std::string& name, const std::string& log) {
    const std::string run = dir_ + "/" + name;
    fs::create_directories(run);
    WriteText(run + "/summary.json", kSummary);
    WriteText(run + "/log.csv", log);
    return run;
  }
  dlmsim::batch_test::Result Report(const std::vector<std::string>& args) {
    std::vector<std::string> all = {"report"};
    all.insert(all.end(), args.begin(), args.end());
    return RunDlmsim(all, dir_, {}, kGuardS);
  }
  void ExpectRejected(const std::vector<std::string>& args, const std::string& says) {
    const auto r = Report(args);
    EXPECT_EQ(r.code, kExitInput) << r.err;
    EXPECT_EQ(Lines(r.err), 1) << r.err;
    EXPECT_THAT(r.err, HasSubstr(says));
  }

  dlmsim::testing::ScratchDir scratch_{"report_cli_test"};
  const std::string dir_ = scratch_.path();
};

TEST_F(ReportCli, BadInputIsOneLineAndExit2) {
  ExpectRejected({dir_ + "/nowhere"}, "nowhere: not a directory");
  ExpectRejected({dir_}, "neither a run directory (summary.json) nor a batch directory (batch.json)");
  const std::string run = MakeRun("run", SmallLog());
  ExpectRejected({run, "--out", dir_ + "/page.txt"}, "--out: expected a FILE.html");
  ExpectRejected({run, "--out", dir_ + "/missing/page.html"}, "--out: " + dir_ + "/missing: no such directory");
  ExpectRejected({run, "--jobs", "-1"}, "--jobs");
  WriteText(run + "/summary.json", "{\"scenario\": ");
  ExpectRejected({run}, run + "/summary.json: not valid JSON");
  EXPECT_FALSE(fs::exists(run + "/report.html"));
}

TEST_F(ReportCli, RunPageShowsEveryCriterionWithItsDescriptionOrADash) {
  const std::string run = MakeRun("run", SmallLog());
  const auto r = Report({run});
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string page = ReadAll(run + "/report.html");
  EXPECT_THAT(page, StartsWith("<!DOCTYPE html>"));
  EXPECT_THAT(page, HasSubstr("<th>PASS/FAIL</th>"));
  EXPECT_THAT(page, HasSubstr("<td>worst distance of a box corner outside the bay</td>"));
  // robot_upright passed and has no description: its row says so with a dash.
  const std::size_t row = page.find("<td>robot_upright</td>");
  ASSERT_NE(row, std::string::npos);
  EXPECT_THAT(page.substr(row, page.find("</tr>", row) - row), HasSubstr("<td>—</td>"));
  EXPECT_THAT(page, HasSubstr("a corner is 0.12 m out"));
  EXPECT_THAT(page, HasSubstr("P → D"));
  // The moment-feedback button's two changes and its time on.
  EXPECT_THAT(page, HasSubstr("2 changes. On for 0.5 s (25 % of the run)."));
  EXPECT_THAT(page, HasSubstr("<td class=\"num\" data-sort=\"1.25\">1.25</td><td>on</td>"));
  // The figures the log's columns allow, inline; no model.xml, so no slot in the odometry.
  for (const char* fig : {"fig-odometry", "fig-sagittal", "fig-yaw", "fig-haptic"}) {
    EXPECT_THAT(page, HasSubstr(std::string("id=\"") + fig + "\" class=\"plot\"><svg")) << fig;
  }
  EXPECT_THAT(page, Not(HasSubstr("fig-contact")));
  EXPECT_THAT(page, Not(HasSubstr("http://www.w3.org/1999/xlink\" href=\"http")));
}

TEST_F(ReportCli, TheSameRunGivesTheSamePage) {
  const std::string run = MakeRun("run", SmallLog());
  ASSERT_EQ(Report({run, "--out", dir_ + "/a.html"}).code, 0);
  ASSERT_EQ(Report({run, "--out", dir_ + "/b.html"}).code, 0);
  const std::string a = ReadAll(dir_ + "/a.html");
  EXPECT_GT(a.size(), 10000u);
  EXPECT_EQ(a, ReadAll(dir_ + "/b.html"));
}

TEST_F(ReportCli, ALogItCannotReadStillGivesAPageThatSaysWhere) {
  std::string log = SmallLog();
  log.insert(log.find('\n', log.find('\n') + 1) + 1, "0.01,zero,0,0,0,0,0,0,0\n");  // line 3
  const std::string run = MakeRun("run", log);
  const auto r = Report({run});
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string page = ReadAll(run + "/report.html");
  EXPECT_THAT(page, HasSubstr("Figures could not be drawn: " + run + "/log.csv:3: robot_x_m: expected a number"));
  EXPECT_THAT(page, HasSubstr("box_in_slot"));
}

TEST_F(ReportCli, BatchPageCountsRatesWithWilsonIntervalsAndGroupsThatNeverRan) {
  // Group a: 7 of 10 pass (runs without directories: listed, not linked); group b: never ran;
  // group c: one run that crashed, with its error.json.
  const std::string batch = dir_ + "/batch";
  fs::create_directories(batch + "/c-0012");
  WriteText(batch + "/c-0012/error.json",
            R"({"verdict": "error", "reason": "worker killed by signal 11", "error_type": "crash",)"
            R"( "wall_time_s": 0.2, "stderr": "Segmentation fault"})");
  std::string runs;
  auto add = [&runs](int i, const std::string& group, const std::string& verdict, const std::string& criteria) {
    runs += std::string(runs.empty() ? "" : ",\n") + R"({"index": )" + std::to_string(i) + R"(, "id": ")" + group +
            "-" + std::string(i < 10 ? "000" : "00") + std::to_string(i) + R"(", "scenario": ")" + group +
            R"(", "group": {"scenario": ")" + group + R"("}, "verdict": ")" + verdict + R"(", "overrides": ["seed=)" +
            std::to_string(i % 5 + 1) + R"("], "criteria": [)" + criteria + R"(], "metrics": {}, "wall_time_s": 1})";
  };
  const std::string failed = R"({"name": "box_in_slot", "pass": false, "value": 0.1, "limit": 0.002, "unit": "m"})";
  const std::string passed = R"({"name": "box_in_slot", "pass": true, "value": 0, "limit": 0.002, "unit": "m"})";
  for (int i = 0; i < 10; ++i) add(i, "a", i < 7 ? "pass" : "fail", i < 7 ? passed : failed);
  add(10, "b", "skipped", "");
  add(11, "b", "skipped", "");
  add(12, "c", "error", "");
  WriteText(batch + "/batch.json", R"({"batch": "hand_made", "group_by": ["scenario"], "runs": [)" + runs + "]}");
  const auto r = Report({batch});
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string page = ReadAll(batch + "/batch.html");
  EXPECT_THAT(page, HasSubstr("<td class=\"num\" data-sort=\"0.7\">70.0 %</td><td class=\"num\">39.7 – 89.2 %</td>"));
  EXPECT_THAT(page, HasSubstr("<td>b</td><td class=\"num\" data-sort=\"2\">2</td>"));
  EXPECT_THAT(page, HasSubstr(">not run</td><td class=\"num\">—</td>"));
  // The failed criterion counted by name: 3 runs of the 10 that graded it.
  EXPECT_THAT(page, HasSubstr("<td>box_in_slot</td><td class=\"num\" data-sort=\"3\">3</td>"));
  EXPECT_THAT(page, HasSubstr("<a href=\"c-0012/report.html\">c-0012</a>"));
  EXPECT_THAT(page, Not(HasSubstr("href=\"a-0001/report.html\"")));
  EXPECT_THAT(page, HasSubstr("id=\"fig-success_seed\""));
  const std::string crashed = ReadAll(batch + "/c-0012/report.html");
  EXPECT_THAT(crashed, HasSubstr("worker killed by signal 11"));
  EXPECT_THAT(crashed, HasSubstr("Segmentation fault"));
}

}  // namespace
