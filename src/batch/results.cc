#include "batch/results.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

#include "batch/json_read.h"
#include "core/error.h"
#include "core/output.h"

namespace dlmsim::batch {
namespace {

namespace fs = std::filesystem;

// A run directory's JSON record, when it is there and an object.
std::optional<Json> ReadJson(const std::string& path) {
  JsonFile f = ReadJsonFile(path);
  if (f.status != JsonFile::Status::kOk || !f.value.is_object()) return std::nullopt;
  return std::move(f.value);
}

bool IsCompleteSummary(const Json& j) {
  return j.contains("verdict") && j["verdict"].is_string() && j.contains("criteria") && j["criteria"].is_array() &&
         j.contains("metrics") && j["metrics"].is_object();
}

std::string Str(const Json& j, const char* key) { return JsonString(j, key); }
double Num(const Json& j, const char* key) { return JsonNumber(j, key, 0.0); }
bool Flag(const Json& j, const char* key, bool fallback) { return JsonFlag(j, key, fallback); }

std::string Fixed3(double v) {
  char buf[48];
  std::snprintf(buf, sizeof(buf), "%.3f", v);
  return buf;
}

std::string G4(double v) {
  char buf[48];
  std::snprintf(buf, sizeof(buf), "%.4g", v);
  return buf;
}

// Keeps valid UTF-8 and the characters XML 1.0 allows, escaping markup; invalid bytes become '?'.
std::string XmlEscape(const std::string& s, bool attribute) {
  std::string out;
  for (std::size_t i = 0; i < s.size();) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    if (c < 0x80) {
      ++i;
      switch (c) {
        case '&':
          out += "&amp;";
          break;
        case '<':
          out += "&lt;";
          break;
        case '>':
          out += "&gt;";
          break;
        case '"':
          out += attribute ? "&quot;" : "\"";
          break;
        case '\n':
          out += attribute ? "&#10;" : "\n";
          break;
        case '\r':
          out += attribute ? "&#13;" : "\n";
          break;
        case '\t':
          out += attribute ? "&#9;" : "\t";
          break;
        default:
          if (c >= 0x20) out += static_cast<char>(c);
      }
      continue;
    }
    int extra = (c & 0xE0) == 0xC0 && c >= 0xC2 ? 1 : (c & 0xF0) == 0xE0 ? 2 : (c & 0xF8) == 0xF0 && c <= 0xF4 ? 3 : -1;
    bool ok = extra > 0 && i + static_cast<std::size_t>(extra) < s.size();
    for (int k = 1; ok && k <= extra; ++k) {
      ok = i + k < s.size() && (static_cast<unsigned char>(s[i + k]) & 0xC0) == 0x80;
    }
    if (ok && extra >= 2) {
      const unsigned char c1 = static_cast<unsigned char>(s[i + 1]);
      ok = !((c == 0xE0 && c1 < 0xA0) || (c == 0xED && c1 > 0x9F) || (c == 0xF0 && c1 < 0x90) ||
             (c == 0xF4 && c1 > 0x8F) || (c == 0xEF && c1 == 0xBF && static_cast<unsigned char>(s[i + 2]) >= 0xBE));
    }
    if (!ok) {
      out += '?';
      ++i;
      continue;
    }
    out.append(s, i, static_cast<std::size_t>(extra) + 1);
    i += static_cast<std::size_t>(extra) + 1;
  }
  return out;
}

std::string CsvCell(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

std::string CsvValue(const Json& v) {
  if (v.is_null()) return "";
  if (v.is_string()) return CsvCell(v.get<std::string>());
  return CsvCell(v.dump());
}

std::string GroupLabel(const RunSpec& r) {
  std::string s;
  for (const auto& [k, v] : r.group) s += (s.empty() ? "" : ", ") + k + "=" + v;
  return s;
}

// Groups in order of first appearance by run index.
std::vector<std::pair<const RunSpec*, VerdictCounts>> Groups(const std::vector<RunSpec>& runs,
                                                             const std::vector<RunOutcome>& outcomes) {
  std::vector<std::pair<const RunSpec*, VerdictCounts>> groups;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    auto it =
        std::find_if(groups.begin(), groups.end(), [&](const auto& g) { return g.first->group == runs[i].group; });
    if (it == groups.end()) {
      groups.push_back({&runs[i], {}});
      it = groups.end() - 1;
    }
    it->second.Add(outcomes[i].verdict);
  }
  return groups;
}

std::string CriteriaTable(const Json& summary) {
  std::string out;
  if (!summary.is_object() || !summary.contains("criteria")) return out;
  for (const auto& c : summary["criteria"]) {
    char line[320];
    const bool pass = Flag(c, "pass", false);
    std::snprintf(line, sizeof(line), "%-22s %-4s value %-12s limit %-12s %s\n", Str(c, "name").c_str(),
                  pass ? "PASS" : "FAIL", G4(Num(c, "value")).c_str(), G4(Num(c, "limit")).c_str(),
                  Str(c, "unit").c_str());
    out += line;
    if (!pass && !Str(c, "reason").empty()) out += "    " + Str(c, "reason") + "\n";
  }
  return out;
}

}  // namespace

bool HasCompleteSummary(const std::string& dir) {
  const auto j = ReadJson(dir + "/summary.json");
  return j && IsCompleteSummary(*j);
}

bool HasFinishedRun(const std::string& dir) {
  const auto j = ReadJson(dir + "/summary.json");
  if (!j || !IsCompleteSummary(*j) || Str(*j, "end_reason") == "interrupted") return false;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(dir, ec)) {
    if (e.path().extension() == StreamedFile::kPartialSuffix) return false;
  }
  return !ec;
}

std::optional<RunOutcome> LoadRunDir(const std::string& dir) {
  if (auto j = ReadJson(dir + "/summary.json"); j && IsCompleteSummary(*j)) {
    RunOutcome o;
    o.verdict = Str(*j, "verdict");
    if (o.verdict != "pass" && o.verdict != "fail") o.verdict = "error";
    o.reason = Str(*j, "reason");
    if (o.verdict == "error") o.error_type = "runtime";
    o.wall_time_s = Num(*j, "wall_time_s");
    o.summary = std::move(*j);
    return o;
  }
  if (auto j = ReadJson(dir + "/error.json")) {
    RunOutcome o;
    o.verdict = "error";
    o.reason = Str(*j, "reason");
    o.error_type = Str(*j, "error_type");
    o.wall_time_s = Num(*j, "wall_time_s");
    o.stderr_tail = Str(*j, "stderr");
    return o;
  }
  return std::nullopt;
}

std::string ErrorJson(const RunOutcome& o) {
  const Json j = {{"verdict", "error"},
                  {"reason", o.reason},
                  {"error_type", o.error_type},
                  {"wall_time_s", o.wall_time_s},
                  {"stderr", o.stderr_tail}};
  return j.dump(2, ' ', false, Json::error_handler_t::replace) + "\n";
}

std::string FailureText(const RunOutcome& o) {
  std::string out;
  if (o.summary.is_object() && o.summary.contains("criteria")) {
    for (const auto& c : o.summary["criteria"]) {
      if (Flag(c, "pass", true)) continue;
      const std::string unit = Str(c, "unit");
      std::string t = Str(c, "name") + " = " + G4(Num(c, "value")) + " " + unit + " (limit " + G4(Num(c, "limit")) +
                      " " + unit + ")";
      if (!Str(c, "reason").empty()) t += ": " + Str(c, "reason");
      out += (out.empty() ? "" : "; ") + t;
    }
  }
  if (out.empty()) out = o.reason;
  if (out.empty()) out = o.verdict;
  return out;
}

Json BatchJson(const BatchHeader& h, const std::vector<RunSpec>& runs, const std::vector<RunOutcome>& outcomes) {
  Json j;
  j["batch"] = h.plan->name;
  j["group_by"] = h.plan->group_by.empty() ? std::vector<std::string>{"scenario"} : h.plan->group_by;
  if (h.shard) j["shard"] = {{"index", h.shard->index}, {"count", h.shard->count}};
  j["runs_total"] = h.plan->runs.size();
  VerdictCounts all;
  double wall = 0.0;
  for (const auto& o : outcomes) {
    all.Add(o.verdict);
    wall += o.wall_time_s;
  }
  j["summary"] = all.ToJson();
  Json groups = Json::array();
  for (const auto& [spec, counts] : Groups(runs, outcomes)) {
    Json g = Json::object();
    for (const auto& [k, v] : spec->group) g[k] = v;
    Json e = {{"group", g}};
    e.update(counts.ToJson());
    groups.push_back(e);
  }
  j["groups"] = groups;
  j["wall_time_s"] = wall;
  Json list = Json::array();
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const RunSpec& r = runs[i];
    const RunOutcome& o = outcomes[i];
    Json group = Json::object();
    for (const auto& [k, v] : r.group) group[k] = v;
    Json e = {
        {"index", r.index},         {"id", r.id},     {"scenario", r.scenario}, {"scenario_file", r.scenario_file},
        {"overrides", r.overrides}, {"group", group}, {"verdict", o.verdict},   {"reason", o.reason}};
    if (!o.error_type.empty()) e["error_type"] = o.error_type;
    const Json& s = o.summary;
    e["criteria"] = s.is_object() && s.contains("criteria") ? s["criteria"] : Json::array();
    e["metrics"] = s.is_object() && s.contains("metrics") ? s["metrics"] : Json::object();
    if (s.is_object() && s.contains("expect")) e["expect"] = s["expect"];
    if (s.is_object() && s.contains("seed")) e["seed"] = s["seed"];
    if (s.is_object() && s.contains("sim_time_s")) e["sim_time_s"] = s["sim_time_s"];
    e["wall_time_s"] = o.wall_time_s;
    list.push_back(e);
  }
  j["runs"] = list;
  return j;
}

std::string BatchCsv(const std::vector<RunSpec>& runs, const std::vector<RunOutcome>& outcomes) {
  // Columns: the run, then every override key, criterion and metric in order of first appearance.
  std::vector<std::string> keys, criteria, metrics;
  auto note = [](std::vector<std::string>* v, const std::string& k) {
    if (std::find(v->begin(), v->end(), k) == v->end()) v->push_back(k);
  };
  for (std::size_t i = 0; i < runs.size(); ++i) {
    for (const auto& o : runs[i].overrides) note(&keys, o.substr(0, o.find('=')));
    const Json& s = outcomes[i].summary;
    if (!s.is_object()) continue;
    for (const auto& c : s["criteria"]) note(&criteria, Str(c, "name"));
    for (const auto& [k, v] : s["metrics"].items()) note(&metrics, k);
  }
  std::vector<std::string> used = {"index", "id", "scenario", "verdict", "reason", "wall_time_s"};
  std::string out = "index,id,scenario,verdict,reason,wall_time_s";
  auto header = [&](const std::string& name, const std::string& prefix) {
    const std::string col = std::find(used.begin(), used.end(), name) == used.end() ? name : prefix + name;
    used.push_back(col);
    out += "," + CsvCell(col);
  };
  for (const auto& k : keys) header(k, "set.");
  for (const auto& k : criteria) header(k, "criterion.");
  for (const auto& k : metrics) header(k, "metric.");
  out += "\n";
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const RunSpec& r = runs[i];
    const RunOutcome& o = outcomes[i];
    out += std::to_string(r.index) + "," + CsvCell(r.id) + "," + CsvCell(r.scenario) + "," + o.verdict + "," +
           CsvCell(o.reason) + "," + CsvValue(Json(o.wall_time_s));
    for (const auto& k : keys) {
      std::string v;
      for (const auto& ov : r.overrides) {
        if (ov.compare(0, k.size() + 1, k + "=") == 0) v = ov.substr(k.size() + 1);
      }
      out += "," + CsvCell(v);
    }
    const Json& s = o.summary;
    for (const auto& k : criteria) {
      Json v;
      if (s.is_object()) {
        for (const auto& c : s["criteria"]) {
          if (Str(c, "name") == k && c.contains("value")) v = c["value"];
        }
      }
      out += "," + CsvValue(v);
    }
    for (const auto& k : metrics) {
      out += "," + CsvValue(s.is_object() && s["metrics"].contains(k) ? s["metrics"][k] : Json());
    }
    out += "\n";
  }
  return out;
}

std::string JunitXml(const BatchHeader& h, const std::vector<RunSpec>& runs, const std::vector<RunOutcome>& outcomes,
                     const std::string& timestamp, const std::string& hostname) {
  VerdictCounts all;
  double wall = 0.0;
  for (const auto& o : outcomes) {
    all.Add(o.verdict);
    wall += o.wall_time_s;
  }
  std::ostringstream x;
  x << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  x << "<testsuite name=\"" << XmlEscape("dlmsim." + h.plan->name, true) << "\" timestamp=\"" << timestamp
    << "\" hostname=\"" << XmlEscape(hostname.empty() ? "localhost" : hostname, true) << "\" tests=\"" << all.runs
    << "\" failures=\"" << all.fail << "\" errors=\"" << all.error << "\" skipped=\"" << all.skipped << "\" time=\""
    << Fixed3(wall) << "\">\n";
  x << "  <properties>\n";
  auto prop = [&x](const std::string& k, const std::string& v) {
    x << "    <property name=\"" << XmlEscape(k, true) << "\" value=\"" << XmlEscape(v, true) << "\"/>\n";
  };
  std::string group_by;
  for (const auto& g : h.plan->group_by) group_by += (group_by.empty() ? "" : ",") + g;
  prop("batch", h.plan->name);
  prop("group_by", group_by.empty() ? "scenario" : group_by);
  prop("runs_total", std::to_string(h.plan->runs.size()));
  if (h.shard) prop("shard", std::to_string(h.shard->index) + "/" + std::to_string(h.shard->count));
  x << "  </properties>\n";
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const RunSpec& r = runs[i];
    const RunOutcome& o = outcomes[i];
    x << "  <testcase name=\"" << XmlEscape(r.id, true) << "\" classname=\""
      << XmlEscape("dlmsim." + h.plan->name + "." + r.scenario, true) << "\" time=\"" << Fixed3(o.wall_time_s) << "\"";
    if (o.verdict == "pass") {
      x << "/>\n";
      continue;
    }
    x << ">\n";
    if (o.verdict == "fail") {
      x << "    <failure message=\"" << XmlEscape(FailureText(o), true) << "\" type=\"criteria\">"
        << XmlEscape(o.reason + "\n" + CriteriaTable(o.summary), false) << "</failure>\n";
    } else if (o.verdict == "skipped") {
      x << "    <skipped/>\n";
    } else {
      x << "    <error message=\"" << XmlEscape(o.reason, true) << "\" type=\""
        << XmlEscape(o.error_type.empty() ? "error" : o.error_type, true) << "\">"
        << XmlEscape(o.stderr_tail.empty() ? o.reason : o.stderr_tail, false) << "</error>\n";
    }
    x << "  </testcase>\n";
  }
  x << "  <system-out>" << XmlEscape(GroupTable(runs, outcomes), false) << "</system-out>\n";
  x << "  <system-err></system-err>\n";
  x << "</testsuite>\n";
  return x.str();
}

std::string GroupTable(const std::vector<RunSpec>& runs, const std::vector<RunOutcome>& outcomes) {
  const auto groups = Groups(runs, outcomes);
  std::size_t width = 5;
  for (const auto& [spec, c] : groups) width = std::max(width, GroupLabel(*spec).size());
  std::string out;
  char line[512];
  auto row = [&](const std::string& label, const VerdictCounts& c) {
    // A group none of whose runs ran (an interrupted batch) has no success rate, not 0 %.
    char rate[16];
    if (c.runs > 0 && c.skipped == c.runs) {
      std::snprintf(rate, sizeof(rate), "%8s", "not run");
    } else {
      std::snprintf(rate, sizeof(rate), "%7.1f%%", 100.0 * c.Rate());
    }
    std::snprintf(line, sizeof(line), "%-*s %5d %5d %5d %6d %8d %s\n", static_cast<int>(width), label.c_str(), c.runs,
                  c.pass, c.fail, c.error, c.skipped, rate);
    out += line;
  };
  std::snprintf(line, sizeof(line), "%-*s %5s %5s %5s %6s %8s %8s\n", static_cast<int>(width), "group", "runs", "pass",
                "fail", "error", "skipped", "success");
  out += line;
  VerdictCounts all;
  for (const auto& [spec, c] : groups) {
    row(GroupLabel(*spec), c);
    all.runs += c.runs;
    all.pass += c.pass;
    all.fail += c.fail;
    all.error += c.error;
    all.skipped += c.skipped;
  }
  if (groups.size() > 1) row("all", all);
  return out;
}

int BatchExitCode(const std::vector<RunOutcome>& outcomes) {
  for (const auto& o : outcomes) {
    if (o.verdict != "pass") return kExitFail;
  }
  return kExitPass;
}

void WriteAggregates(const BatchHeader& h, const std::vector<RunSpec>& runs, const std::vector<RunOutcome>& outcomes,
                     const std::string& out_dir, const std::string& junit) {
  WriteFileAtomic(out_dir + "/batch.json",
                  BatchJson(h, runs, outcomes).dump(2, ' ', false, Json::error_handler_t::replace) + "\n");
  WriteFileAtomic(out_dir + "/batch.csv", BatchCsv(runs, outcomes));
  if (!junit.empty()) {
    std::error_code ec;
    const fs::path parent = fs::path(junit).parent_path();
    if (!parent.empty()) fs::create_directories(parent, ec);
    char host[256] = "";
    gethostname(host, sizeof(host) - 1);
    std::time_t now = std::time(nullptr);
    std::tm tm{};
    gmtime_r(&now, &tm);
    char stamp[32];
    std::strftime(stamp, sizeof(stamp), "%Y-%m-%dT%H:%M:%S", &tm);
    WriteFileAtomic(junit, JunitXml(h, runs, outcomes, stamp, host));
  }
}

}  // namespace dlmsim::batch
