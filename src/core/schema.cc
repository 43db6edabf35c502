#include "core/schema.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include <yaml-cpp/eventhandler.h>

#include "core/error.h"
#include "core/nearest_name.h"
#include "core/utf8.h"

namespace dlmsim {
namespace {

constexpr std::size_t kMaxFileBytes = 1 << 20;

std::string Shown(const YAML::Node& n) {
  if (n.IsScalar()) return Quoted(n.Scalar(), 40);
  if (n.IsSequence()) return "a list";
  if (n.IsMap()) return "a mapping";
  return "nothing";
}

[[noreturn]] void Fail(const std::string& where, const std::string& key, const std::string& expect,
                       const YAML::Node& got) {
  throw InputError(where + ": " + key + ": expected " + expect + ", got " + Shown(got));
}

std::string RangeText(double min, double max) {
  std::ostringstream s;
  s << "[" << min << ", " << max << "]";
  return s.str();
}

// The shortest decimal text that reads back as exactly `v`; null for NaN (unset).
YAML::Node ExactNumber(double v) {
  if (std::isnan(v)) return YAML::Node();
  char buf[40];
  for (int digits = 15; digits <= 17; ++digits) {
    std::snprintf(buf, sizeof(buf), "%.*g", digits, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  return YAML::Node(std::string(buf));
}

YAML::Node FlowList(const YAML::Node& items) {
  YAML::Node list = items;
  list.SetStyle(YAML::EmitterStyle::Flow);
  return list;
}

bool ParseDouble(const YAML::Node& n, double* out) {
  if (!n.IsScalar()) return false;
  try {
    *out = n.as<double>();
  } catch (const YAML::Exception&) {
    return false;
  }
  return true;
}

// Validates UTF-8, finds the first tab used for indentation and bounds the flow nesting
// depth (yaml-cpp recurses per level: a file of 500 000 '[' would take seconds or the stack);
// returns "" when clean.
std::string CheckText(const std::string& text) {
  constexpr int kMaxDepth = 64;
  int line = 1;
  bool at_line_start = true;
  int depth = 0;
  char quote = 0;
  bool comment = false;
  for (std::size_t i = 0; i < text.size();) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (c == '\n') {
      ++line;
      at_line_start = true;
      comment = false;
      if (quote == '\'') quote = 0;  // an apostrophe in a plain scalar ends with its line
      ++i;
      continue;
    }
    if (!comment) {
      if (quote) {
        if (c == static_cast<unsigned char>(quote)) quote = 0;
      } else if (c == '"' || c == '\'') {
        quote = static_cast<char>(c);
      } else if (c == '#') {
        comment = true;
      } else if (c == '[' || c == '{') {
        if (++depth > kMaxDepth) return std::to_string(line) + ": nesting deeper than 64 levels";
      } else if ((c == ']' || c == '}') && depth > 0) {
        --depth;
      }
    }
    if (c == '\t' && at_line_start) return std::to_string(line) + ": tab in indentation (YAML indents with spaces)";
    if (c != ' ') at_line_start = false;
    if (c == 0) return std::to_string(line) + ": NUL byte (not a text file)";
    const std::size_t n = Utf8SequenceLength(text, i);
    if (n == 0) return std::to_string(line) + ": not valid UTF-8";
    i += n;
  }
  return "";
}

// Records where the second document of a stream starts; ignores everything else.
class SecondDocument : public YAML::EventHandler {
 public:
  void OnDocumentStart(const YAML::Mark& mark) override {
    if (++documents_ == 2) mark_ = mark;
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t, const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
  const YAML::Mark& mark() const { return mark_; }

 private:
  int documents_ = 0;
  YAML::Mark mark_ = YAML::Mark::null_mark();
};

}  // namespace

std::string Where(const std::string& file, const YAML::Node& node) {
  const YAML::Mark m = node.Mark();
  if (m.line < 0) return file;
  return file + ":" + std::to_string(m.line + 1);
}

YAML::Node LoadYamlString(const std::string& text, const std::string& source) {
  const std::string bad = CheckText(text);
  if (!bad.empty()) throw InputError(source + ":" + bad);
  try {
    // Not YAML::LoadAll: yaml-cpp 0.7's never returns, allocating without bound, when a ','
    // stands at the top level (a file "," or "[a],": jbeder/yaml-cpp#1040, fixed upstream in
    // 0.8.0 by #1319); the parser reports that ',' as the start of a document, forever. So:
    // the first document, then one more step of the parser to see whether a second follows.
    const YAML::Node root = YAML::Load(text);
    std::istringstream in(text);
    YAML::Parser parser(in);
    SecondDocument second;
    if (parser.HandleNextDocument(second) && parser.HandleNextDocument(second)) {
      const YAML::Mark& m = second.mark();
      const std::string at = source + ":" + std::to_string(m.line + 1);
      const auto pos = static_cast<std::size_t>(m.pos);  // >= 0: the mark of a token
      if (pos < text.size() && text[pos] == ',') {
        throw InputError(at + ": YAML syntax error: ',' outside a [list] or {mapping}");
      }
      throw InputError(at + ": a second YAML document ('---' or '...'); a file holds one document");
    }
    return root;
  } catch (const YAML::Exception& e) {
    const int line = e.mark.line >= 0 ? e.mark.line + 1 : 0;
    // yaml-cpp's messages can quote the input (e.g. an unknown escape character).
    throw InputError(source + (line > 0 ? ":" + std::to_string(line) : "") +
                     ": YAML syntax error: " + Printable(e.msg));
  }
}

YAML::Node LoadYamlFile(const std::string& path, const char* what) {
  std::error_code ec;
  if (std::filesystem::exists(path, ec) && !std::filesystem::is_regular_file(path, ec)) {
    throw InputError(path + ": not a regular file (expected a " + std::string(what) + " file)");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open " + what + " file");
  in.seekg(0, std::ios::end);
  const auto size = static_cast<std::size_t>(std::max<std::streamoff>(0, in.tellg()));
  if (size > kMaxFileBytes) {
    throw InputError(path + ": file is " + std::to_string(size) + " bytes; " + what + " files are limited to 1 MiB");
  }
  in.seekg(0);
  std::string text(size, '\0');
  in.read(text.data(), static_cast<std::streamsize>(size));
  const YAML::Node root = LoadYamlString(text, path);
  if (!root || root.IsNull())
    throw InputError(path + ": empty " + std::string(what) + " file (expected a YAML mapping)");
  if (!root.IsMap()) throw InputError(Where(path, root) + ": expected a YAML mapping of keys at the top level");
  return root;
}

void Schema::Number(const std::string& key, double* target, double min, double max) {
  const std::string expect = "a number in " + RangeText(min, max);
  fields_.push_back({key, expect, [=](const YAML::Node& n, const std::string& where) {
                       double v;
                       if (!ParseDouble(n, &v)) Fail(where, key, expect, n);
                       if (!std::isfinite(v)) Fail(where, key, "a finite number in " + RangeText(min, max), n);
                       if (v < min || v > max) Fail(where, key, expect, n);
                       *target = v;
                     }});
  fields_.back().read = [target] { return ExactNumber(*target); };
}

void Schema::Integer(const std::string& key, std::int64_t* target, std::int64_t min, std::int64_t max) {
  const std::string expect = "an integer in " + RangeText(static_cast<double>(min), static_cast<double>(max));
  fields_.push_back({key, expect, [=](const YAML::Node& n, const std::string& where) {
                       std::int64_t v;
                       try {
                         if (!n.IsScalar()) Fail(where, key, expect, n);
                         v = n.as<std::int64_t>();
                       } catch (const YAML::Exception&) {
                         Fail(where, key, expect, n);
                       }
                       if (v < min || v > max) Fail(where, key, expect, n);
                       *target = v;
                     }});
  fields_.back().read = [target] { return YAML::Node(std::to_string(*target)); };
}

void Schema::Unsigned(const std::string& key, std::uint64_t* target) {
  const std::string expect = "a non-negative integer";
  fields_.push_back({key, expect, [=](const YAML::Node& n, const std::string& where) {
                       if (!n.IsScalar() || n.Scalar().empty() || n.Scalar()[0] == '-') Fail(where, key, expect, n);
                       try {
                         *target = n.as<std::uint64_t>();
                       } catch (const YAML::Exception&) {
                         Fail(where, key, expect, n);
                       }
                     }});
  fields_.back().read = [target] { return YAML::Node(std::to_string(*target)); };
}

void Schema::Bool(const std::string& key, bool* target) {
  const std::string expect = "true or false";
  fields_.push_back({key, expect, [=](const YAML::Node& n, const std::string& where) {
                       try {
                         if (!n.IsScalar()) Fail(where, key, expect, n);
                         *target = n.as<bool>();
                       } catch (const YAML::Exception&) {
                         Fail(where, key, expect, n);
                       }
                     }});
  fields_.back().read = [target] { return YAML::Node(std::string(*target ? "true" : "false")); };
}

void Schema::String(const std::string& key, std::string* target) {
  const std::string expect = "a string";
  fields_.push_back({key, expect, [=](const YAML::Node& n, const std::string& where) {
                       if (!n.IsScalar()) Fail(where, key, expect, n);
                       *target = n.Scalar();
                     }});
  fields_.back().read = [target] { return YAML::Node(*target); };
}

void Schema::Enum(const std::string& key, std::string* target, const std::vector<std::string>& options) {
  std::string expect = "one of";
  for (const auto& o : options) expect += " " + o;
  fields_.push_back({key, expect, [=](const YAML::Node& n, const std::string& where) {
                       if (!n.IsScalar()) Fail(where, key, expect, n);
                       for (const auto& o : options) {
                         if (n.Scalar() == o) {
                           *target = o;
                           return;
                         }
                       }
                       Fail(where, key, expect, n);
                     }});
  // An empty value is none of the options: unset (e.g. expect.verdict of a scenario that
  // expects nothing), so it is not written.
  fields_.back().read = [target] { return target->empty() ? YAML::Node() : YAML::Node(*target); };
}

void Schema::Vec3(const std::string& key, std::array<double, 3>* target, double min, double max) {
  const std::string expect = "a list of 3 numbers in " + RangeText(min, max);
  fields_.push_back({key, expect, [=](const YAML::Node& n, const std::string& where) {
                       if (!n.IsSequence() || n.size() != 3) Fail(where, key, expect, n);
                       std::array<double, 3> v;
                       for (std::size_t i = 0; i < 3; ++i) {
                         if (!ParseDouble(n[i], &v[i]) || !std::isfinite(v[i]) || v[i] < min || v[i] > max) {
                           Fail(where, key + "[" + std::to_string(i) + "]", "a finite number in " + RangeText(min, max),
                                n[i]);
                         }
                       }
                       *target = v;
                     }});
  fields_.back().read = [target] {
    YAML::Node v(YAML::NodeType::Sequence);
    for (double x : *target) v.push_back(ExactNumber(x));
    return FlowList(v);
  };
}

void Schema::StringList(const std::string& key, std::vector<std::string>* target) {
  const std::string expect = "a list of strings";
  fields_.push_back({key, expect, [=](const YAML::Node& n, const std::string& where) {
                       if (!n.IsSequence()) Fail(where, key, expect, n);
                       std::vector<std::string> v;
                       for (const auto& e : n) {
                         if (!e.IsScalar()) Fail(where, key, expect, e);
                         v.push_back(e.Scalar());
                       }
                       *target = std::move(v);
                     }});
  fields_.back().read = [target] {
    YAML::Node v(YAML::NodeType::Sequence);
    for (const auto& e : *target) v.push_back(YAML::Node(e));
    return FlowList(v);
  };
}

const SchemaField* Schema::Find(const std::string& key) const {
  for (const auto& f : fields_) {
    if (f.key == key) return &f;
  }
  return nullptr;
}

bool Schema::IsSection(const std::string& prefix) const {
  const std::string p = prefix + ".";
  for (const auto& f : fields_) {
    if (f.key.compare(0, p.size(), p) == 0) return true;
  }
  return false;
}

void Schema::Walk(const YAML::Node& node, const std::string& prefix, const std::string& file,
                  const std::vector<std::string>& skip) const {
  std::set<std::string> seen;
  for (const auto& kv : node) {
    const YAML::Node& k = kv.first;
    if (!k.IsScalar()) throw InputError(Where(file, k) + ": keys must be plain strings");
    const std::string name = k.Scalar();
    if (name.find('.') != std::string::npos) {
      throw InputError(Where(file, k) + ": key " + Quoted(name) + " contains '.'; nest it as a mapping instead");
    }
    const std::string key = prefix.empty() ? name : prefix + "." + name;
    if (!seen.insert(name).second) throw InputError(Where(file, k) + ": " + Printable(key) + ": duplicate key");
    if (prefix.empty() && std::find(skip.begin(), skip.end(), name) != skip.end()) continue;
    const YAML::Node& v = kv.second;
    if (const SchemaField* f = Find(key)) {
      const std::string where = Where(file, v.IsNull() ? k : v);
      f->apply(v, where);
      NoteSource(key, where);
      continue;
    }
    if (IsSection(key)) {
      if (!v.IsMap()) throw InputError(Where(file, k) + ": " + key + ": expected a mapping of keys, got " + Shown(v));
      Walk(v, key, file, {});
      continue;
    }
    if (note_) {
      const std::string note = note_(key);
      if (!note.empty()) throw InputError(Where(file, k) + ": " + Printable(key) + ": " + note);
    }
    // Name the keys that would have been valid here, and the one a typo most likely meant.
    const std::vector<std::string> valid = NamesUnder(prefix, prefix.empty() ? skip : std::vector<std::string>{});
    throw InputError(Where(file, k) + ": unknown key " + Quoted(key) + " (expected one of: " + Joined(valid) + ")" +
                     DidYouMean(name, valid));
  }
}

std::vector<std::string> Schema::NamesUnder(const std::string& prefix, const std::vector<std::string>& extra) const {
  std::set<std::string> names(extra.begin(), extra.end());
  const std::string p = prefix.empty() ? "" : prefix + ".";
  for (const auto& f : fields_) {
    if (f.key.compare(0, p.size(), p) != 0) continue;
    const std::string rest = f.key.substr(p.size());
    names.insert(rest.substr(0, rest.find('.')));
  }
  return {names.begin(), names.end()};
}

std::string Schema::Joined(const std::vector<std::string>& names) {
  std::string valid;
  for (const auto& n : names) valid += (valid.empty() ? "" : ", ") + n;
  return valid;
}

std::string Schema::KeysUnder(const std::string& prefix, const std::vector<std::string>& extra) const {
  return Joined(NamesUnder(prefix, extra));
}

void Schema::ApplyDocument(const YAML::Node& root, const std::string& file,
                           const std::vector<std::string>& skip) const {
  if (!root.IsMap()) throw InputError(Where(file, root) + ": expected a YAML mapping of keys at the top level");
  Walk(root, "", file, skip);
}

void Schema::ApplyOverride(const std::string& assignment) const {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw InputError("--set " + Printable(assignment) + ": expected key=value");
  }
  const std::string key = assignment.substr(0, eq);
  const std::string value = assignment.substr(eq + 1);
  const SchemaField* f = Find(key);
  if (!f) {
    if (IsSection(key))
      throw InputError("--set " + Printable(key) + ": unknown key (it is a section; set one of its keys)");
    if (note_) {
      const std::string note = note_(key);
      if (!note.empty()) throw InputError("--set " + Printable(key) + ": " + note);
    }
    // Name the keys valid beside it: under the longest section of it that exists.
    std::string section = key;
    while (!section.empty()) {
      const auto dot = section.rfind('.');
      section = dot == std::string::npos ? std::string() : section.substr(0, dot);
      if (section.empty() || IsSection(section)) break;
    }
    // The name right under that section is the one that is wrong.
    std::string wrong = section.empty() ? key : key.substr(section.size() + 1);
    wrong = wrong.substr(0, wrong.find('.'));
    const std::vector<std::string> valid = NamesUnder(section);
    throw InputError("--set " + Printable(key) + ": unknown key (expected " +
                     (section.empty() ? std::string("one of: ") : "under " + section + ": ") + Joined(valid) + ")" +
                     DidYouMean(wrong, valid));
  }
  YAML::Node node;
  try {
    node = YAML::Load(value);
  } catch (const YAML::Exception& e) {
    throw InputError("--set " + key + ": value is not valid YAML: " + Printable(e.msg));
  }
  f->apply(node, "--set");
  NoteSource(key, "--set");
}

YAML::Node Schema::Resolved() const {
  YAML::Node root(YAML::NodeType::Map);
  for (const auto& f : fields_) {
    if (!f.read) continue;
    const YAML::Node value = f.read();
    if (value.IsNull()) continue;
    YAML::Node at = root;
    std::size_t start = 0;
    for (std::size_t dot = f.key.find('.'); dot != std::string::npos; dot = f.key.find('.', start)) {
      at.reset(at[f.key.substr(start, dot - start)]);  // reset rebinds; = would assign
      start = dot + 1;
    }
    at[f.key.substr(start)] = value;
  }
  return root;
}

void Schema::NoteSource(const std::string& key, const std::string& where) const {
  for (auto& [k, w] : sources_) {
    if (k == key) {
      w = where;
      return;
    }
  }
  sources_.emplace_back(key, where);
}

std::string Schema::SourceOf(const std::string& key) const {
  for (const auto& [k, w] : sources_) {
    if (k == key) return w;
  }
  return "";
}

}  // namespace dlmsim
