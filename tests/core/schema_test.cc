// Unit tests of the strict YAML input layer: dlmsim::Schema, LoadYamlString, LoadYamlFile
// and Where. Every rejection must be an InputError naming the file, the 1-based line and the
// dotted key, so a user can find the mistake without reading the source.
#include "core/schema.h"

#include <stdlib.h>
#include <unistd.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "core/error.h"
#include "scratch_dir.h"

namespace dlmsim {
namespace {

using ::testing::AllOf;
using ::testing::EndsWith;
using ::testing::HasSubstr;
using ::testing::Not;
using ::testing::StartsWith;

constexpr char kSource[] = "cfg.yaml";

// Runs `fn`, expects an InputError and returns its message ("" and a test failure otherwise).
std::string InputErrorOf(const std::function<void()>& fn) {
  try {
    fn();
  } catch (const InputError& e) {
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "expected InputError, got another exception: " << e.what();
    return "";
  }
  ADD_FAILURE() << "expected InputError, nothing was thrown";
  return "";
}

// Everything the test schema binds, with recognisable defaults.
struct Config {
  double number = 1.0;
  std::int64_t integer = 3;
  std::uint64_t count = 7;
  bool flag = false;
  std::string text = "default";
  std::string mode = "slow";
  std::array<double, 3> vec{0.0, 0.0, 0.0};
  std::vector<std::string> tags{"x"};
  double nested = 0.5;   // outer.inner.value
  double sibling = 2.0;  // outer.gain
  std::string custom;
};

Schema MakeSchema(Config* c) {
  Schema s;
  s.Number("number", &c->number, -10.0, 10.0);
  s.Integer("integer", &c->integer, -5, 100);
  s.Unsigned("count", &c->count);
  s.Bool("flag", &c->flag);
  s.String("text", &c->text);
  s.Enum("mode", &c->mode, {"slow", "fast"});
  s.Vec3("vec", &c->vec, -1.0, 1.0);
  s.StringList("tags", &c->tags);
  s.Number("outer.inner.value", &c->nested, 0.0, 1.0);
  s.Number("outer.gain", &c->sibling, 0.0, 5.0);
  std::string* custom = &c->custom;
  s.Custom({"special", "the word 'magic'", [custom](const YAML::Node& n, const std::string& where) {
              if (!n.IsScalar() || n.Scalar() != "magic") throw InputError(where + ": special: expected magic");
              *custom = n.Scalar();
            }});
  return s;
}

// Parses `text` as the document `kSource` and applies it to `c`.
void Apply(const std::string& text, Config* c) {
  const Schema s = MakeSchema(c);
  s.ApplyDocument(LoadYamlString(text, kSource), kSource);
}

// The message of applying `text` (which must fail).
std::string ApplyError(const std::string& text) {
  Config c;
  return InputErrorOf([&] { Apply(text, &c); });
}

// "cfg.yaml:<line>: <key>: " — the prefix every field error must start with.
std::string At(int line, const std::string& key) {
  return std::string(kSource) + ":" + std::to_string(line) + ": " + key + ": ";
}

// A unique scratch directory per test, removed afterwards.
class SchemaTest : public ::testing::Test {
 protected:
  std::string WriteFile(const std::string& name, const std::string& content) { return scratch_.Write(name, content); }
  dlmsim::testing::ScratchDir scratch_{"schema_test"};
  const std::string dir_ = scratch_.path();
};

// --- accepted values ---------------------------------------------------------------------

TEST_F(SchemaTest, AcceptsGoodValuesOfEveryKind) {
  Config c;
  Apply(
      "number: -2.5\n"
      "integer: 42\n"
      "count: 18446744073709551615\n"
      "flag: true\n"
      "text: hello world\n"
      "mode: fast\n"
      "vec: [0.25, -1, 1]\n"
      "tags: [a, b, c]\n"
      "outer:\n"
      "  inner:\n"
      "    value: 0.75\n"
      "  gain: 4\n"
      "special: magic\n",
      &c);
  EXPECT_DOUBLE_EQ(c.number, -2.5);
  EXPECT_EQ(c.integer, 42);
  EXPECT_EQ(c.count, std::numeric_limits<std::uint64_t>::max());
  EXPECT_TRUE(c.flag);
  EXPECT_EQ(c.text, "hello world");
  EXPECT_EQ(c.mode, "fast");
  EXPECT_EQ(c.vec, (std::array<double, 3>{0.25, -1.0, 1.0}));
  EXPECT_EQ(c.tags, (std::vector<std::string>{"a", "b", "c"}));
  EXPECT_DOUBLE_EQ(c.nested, 0.75);
  EXPECT_DOUBLE_EQ(c.sibling, 4.0);
  EXPECT_EQ(c.custom, "magic");
}

TEST_F(SchemaTest, KeysAbsentFromTheDocumentKeepTheirDefaults) {
  Config c;
  Apply("number: 3\n", &c);
  EXPECT_DOUBLE_EQ(c.number, 3.0);
  EXPECT_EQ(c.integer, 3);
  EXPECT_EQ(c.text, "default");
  EXPECT_EQ(c.mode, "slow");
  EXPECT_DOUBLE_EQ(c.nested, 0.5);
}

TEST_F(SchemaTest, NumberRangeIsInclusive) {
  Config c;
  Apply("number: -10\nouter: {inner: {value: 1.0}}\n", &c);
  EXPECT_DOUBLE_EQ(c.number, -10.0);
  EXPECT_DOUBLE_EQ(c.nested, 1.0);
  Apply("number: 10\nouter: {inner: {value: 0}}\n", &c);
  EXPECT_DOUBLE_EQ(c.number, 10.0);
  EXPECT_DOUBLE_EQ(c.nested, 0.0);
}

TEST_F(SchemaTest, IntegerRangeIsInclusive) {
  Config c;
  Apply("integer: -5\n", &c);
  EXPECT_EQ(c.integer, -5);
  Apply("integer: 100\n", &c);
  EXPECT_EQ(c.integer, 100);
}

TEST_F(SchemaTest, BoolAcceptsFalse) {
  Config c;
  c.flag = true;
  Apply("flag: false\n", &c);
  EXPECT_FALSE(c.flag);
}

TEST_F(SchemaTest, StringAcceptsNumbersAsText) {
  Config c;
  Apply("text: 42\n", &c);
  EXPECT_EQ(c.text, "42");
}

TEST_F(SchemaTest, StringAcceptsValidUtf8) {
  Config c;
  Apply("text: \"caf\xC3\xA9 \xE2\x9C\x93 \xF0\x9F\x9A\x80\"\n", &c);
  EXPECT_EQ(c.text, "caf\xC3\xA9 \xE2\x9C\x93 \xF0\x9F\x9A\x80");
}

TEST_F(SchemaTest, EmptyStringListIsAccepted) {
  Config c;
  Apply("tags: []\n", &c);
  EXPECT_TRUE(c.tags.empty());
}

TEST_F(SchemaTest, CommentsAndBlankLinesAreIgnored) {
  Config c;
  Apply("# a comment\n\nnumber: 4  # trailing\n\n", &c);
  EXPECT_DOUBLE_EQ(c.number, 4.0);
}

// --- rejected values: file, line and dotted key ------------------------------------------

TEST_F(SchemaTest, NumberRejectsText) {
  const std::string m = ApplyError("flag: true\nnumber: fast\n");
  EXPECT_THAT(m, StartsWith(At(2, "number")));
  EXPECT_THAT(m, HasSubstr("expected a number in [-10, 10]"));
  EXPECT_THAT(m, HasSubstr("'fast'"));
}

TEST_F(SchemaTest, NumberRejectsListMappingAndNothing) {
  EXPECT_THAT(ApplyError("number: [1, 2]\n"), AllOf(StartsWith(At(1, "number")), HasSubstr("got a list")));
  EXPECT_THAT(ApplyError("text: a\nnumber: {a: 1}\n"), AllOf(StartsWith(At(2, "number")), HasSubstr("got a mapping")));
  // An empty value has no mark of its own; the error points at the key's line.
  EXPECT_THAT(ApplyError("text: a\n\nnumber:\n"), AllOf(StartsWith(At(3, "number")), HasSubstr("got nothing")));
}

TEST_F(SchemaTest, NumberRejectsNaN) {
  for (const char* v : {".nan", ".NaN", ".NAN"}) {
    const std::string m = ApplyError(std::string("text: a\nnumber: ") + v + "\n");
    EXPECT_THAT(m, StartsWith(At(2, "number"))) << v;
    EXPECT_THAT(m, HasSubstr("finite")) << v;
  }
}

TEST_F(SchemaTest, NumberRejectsInfinity) {
  for (const char* v : {".inf", "-.inf", "+.inf", ".Inf"}) {
    const std::string m = ApplyError(std::string("text: a\nnumber: ") + v + "\n");
    EXPECT_THAT(m, StartsWith(At(2, "number"))) << v;
    EXPECT_THAT(m, HasSubstr("finite")) << v;
  }
}

TEST_F(SchemaTest, NumberRejectsOverflowingLiteral) {
  EXPECT_THAT(ApplyError("number: 1e999\n"), StartsWith(At(1, "number")));
}

TEST_F(SchemaTest, NumberRejectsOutOfRange) {
  EXPECT_THAT(ApplyError("number: 10.0001\n"), AllOf(StartsWith(At(1, "number")), HasSubstr("[-10, 10]")));
  EXPECT_THAT(ApplyError("text: a\nnumber: -11\n"), StartsWith(At(2, "number")));
}

TEST_F(SchemaTest, RejectedNumberLeavesTargetUnchanged) {
  Config c;
  c.number = 1.25;
  InputErrorOf([&] { Apply("number: 99\n", &c); });
  EXPECT_DOUBLE_EQ(c.number, 1.25);
  InputErrorOf([&] { Apply("number: .nan\n", &c); });
  EXPECT_DOUBLE_EQ(c.number, 1.25);
}

TEST_F(SchemaTest, NestedKeyErrorsUseTheDottedKey) {
  const std::string m = ApplyError(
      "number: 1\n"
      "outer:\n"
      "  gain: 1\n"
      "  inner:\n"
      "    value: 2\n");
  EXPECT_THAT(m, StartsWith(At(5, "outer.inner.value")));
  EXPECT_THAT(m, HasSubstr("[0, 1]"));
}

TEST_F(SchemaTest, IntegerRejectsFractionTextAndRange) {
  EXPECT_THAT(ApplyError("integer: 1.5\n"), AllOf(StartsWith(At(1, "integer")), HasSubstr("an integer")));
  EXPECT_THAT(ApplyError("text: a\ninteger: many\n"), StartsWith(At(2, "integer")));
  EXPECT_THAT(ApplyError("integer: 101\n"), StartsWith(At(1, "integer")));
  EXPECT_THAT(ApplyError("integer: -6\n"), StartsWith(At(1, "integer")));
  EXPECT_THAT(ApplyError("integer: [1]\n"), StartsWith(At(1, "integer")));
  EXPECT_THAT(ApplyError("integer: 9223372036854775808\n"), StartsWith(At(1, "integer")));
}

TEST_F(SchemaTest, UnsignedRejectsNegativeTextAndOverflow) {
  EXPECT_THAT(ApplyError("count: -1\n"), AllOf(StartsWith(At(1, "count")), HasSubstr("non-negative integer")));
  EXPECT_THAT(ApplyError("text: a\ncount: lots\n"), StartsWith(At(2, "count")));
  EXPECT_THAT(ApplyError("count: 2.5\n"), StartsWith(At(1, "count")));
  EXPECT_THAT(ApplyError("count: 18446744073709551616\n"), StartsWith(At(1, "count")));
  EXPECT_THAT(ApplyError("count:\n"), StartsWith(At(1, "count")));
}

TEST_F(SchemaTest, BoolRejectsNonBooleans) {
  EXPECT_THAT(ApplyError("flag: maybe\n"), AllOf(StartsWith(At(1, "flag")), HasSubstr("true or false")));
  EXPECT_THAT(ApplyError("text: a\nflag: 2\n"), StartsWith(At(2, "flag")));
  EXPECT_THAT(ApplyError("flag: [true]\n"), StartsWith(At(1, "flag")));
}

TEST_F(SchemaTest, StringRejectsListMappingAndNothing) {
  EXPECT_THAT(ApplyError("text: [a, b]\n"), AllOf(StartsWith(At(1, "text")), HasSubstr("a string")));
  EXPECT_THAT(ApplyError("number: 1\ntext: {a: b}\n"), StartsWith(At(2, "text")));
  EXPECT_THAT(ApplyError("text:\n"), StartsWith(At(1, "text")));
}

TEST_F(SchemaTest, EnumRejectsUnlistedValueAndNamesTheOptions) {
  const std::string m = ApplyError("number: 1\nmode: warp\n");
  EXPECT_THAT(m, StartsWith(At(2, "mode")));
  EXPECT_THAT(m, HasSubstr("one of slow fast"));
  EXPECT_THAT(m, HasSubstr("'warp'"));
  // Matching is exact: no case folding.
  EXPECT_THAT(ApplyError("mode: Fast\n"), StartsWith(At(1, "mode")));
  EXPECT_THAT(ApplyError("mode: [fast]\n"), StartsWith(At(1, "mode")));
}

TEST_F(SchemaTest, Vec3RejectsWrongLength) {
  EXPECT_THAT(ApplyError("vec: [0.1, 0.2]\n"), AllOf(StartsWith(At(1, "vec")), HasSubstr("a list of 3 numbers")));
  EXPECT_THAT(ApplyError("text: a\nvec: [0, 0, 0, 0]\n"), StartsWith(At(2, "vec")));
  EXPECT_THAT(ApplyError("vec: []\n"), StartsWith(At(1, "vec")));
  EXPECT_THAT(ApplyError("vec: 0.5\n"), StartsWith(At(1, "vec")));
}

TEST_F(SchemaTest, Vec3NamesTheBadElement) {
  EXPECT_THAT(ApplyError("vec: [0, text, 0]\n"), StartsWith(At(1, "vec[1]")));
  EXPECT_THAT(ApplyError("vec: [0, 0, .nan]\n"), AllOf(StartsWith(At(1, "vec[2]")), HasSubstr("finite")));
  EXPECT_THAT(ApplyError("vec: [.inf, 0, 0]\n"), StartsWith(At(1, "vec[0]")));
  EXPECT_THAT(ApplyError("vec: [0, 1.5, 0]\n"), AllOf(StartsWith(At(1, "vec[1]")), HasSubstr("[-1, 1]")));
  // Block-style list: the element's own line is reported.
  EXPECT_THAT(ApplyError("vec:\n  - 0\n  - 0\n  - 7\n"), StartsWith(std::string(kSource) + ":"));
  EXPECT_THAT(ApplyError("vec:\n  - 0\n  - 0\n  - 7\n"), HasSubstr("vec[2]"));
}

TEST_F(SchemaTest, RejectedVec3LeavesTargetUnchanged) {
  Config c;
  c.vec = {0.1, 0.2, 0.3};
  InputErrorOf([&] { Apply("vec: [0.5, 0.5, 5]\n", &c); });
  EXPECT_EQ(c.vec, (std::array<double, 3>{0.1, 0.2, 0.3}));
}

TEST_F(SchemaTest, StringListRejectsScalarAndNestedLists) {
  EXPECT_THAT(ApplyError("tags: a\n"), AllOf(StartsWith(At(1, "tags")), HasSubstr("a list of strings")));
  EXPECT_THAT(ApplyError("tags: [a, [b]]\n"), HasSubstr("tags: expected a list of strings"));
  EXPECT_THAT(ApplyError("tags: [a, {b: c}]\n"), HasSubstr("tags: expected a list of strings"));
}

TEST_F(SchemaTest, CustomFieldReceivesTheLocation) {
  EXPECT_THAT(ApplyError("number: 1\nspecial: plain\n"), StartsWith(At(2, "special")));
}

// --- structure ---------------------------------------------------------------------------

TEST_F(SchemaTest, UnknownTopLevelKeyListsValidKeys) {
  const std::string m = ApplyError("number: 1\nnumbr: 2\n");
  EXPECT_THAT(m, StartsWith(std::string(kSource) + ":2: unknown key 'numbr'"));
  EXPECT_THAT(m, HasSubstr("expected one of: count, flag, integer, mode, number, outer, special, tags, text, vec"));
  EXPECT_THAT(m, EndsWith("; did you mean 'number'?"));
}

TEST_F(SchemaTest, UnknownNestedKeyListsTheSectionsKeys) {
  const std::string m = ApplyError("outer:\n  gain: 1\n  inner:\n    valeu: 0.1\n");
  EXPECT_THAT(m, StartsWith(std::string(kSource) + ":4: unknown key 'outer.inner.valeu'"));
  EXPECT_THAT(m, HasSubstr("expected one of: value)"));
  const std::string m2 = ApplyError("outer:\n  gian: 1\n");
  EXPECT_THAT(m2, StartsWith(std::string(kSource) + ":2: unknown key 'outer.gian'"));
  EXPECT_THAT(m2, HasSubstr("expected one of: gain, inner); did you mean 'gain'?"));
  // A word that is no typo of a valid key gets the list alone.
  EXPECT_THAT(ApplyError("outer:\n  velocity: 1\n"), Not(HasSubstr("did you mean")));
}

TEST_F(SchemaTest, DuplicateKeyIsRejected) {
  const std::string m = ApplyError("number: 1\ntext: a\nnumber: 2\n");
  EXPECT_THAT(m, StartsWith(std::string(kSource) + ":3: number: duplicate key"));
}

TEST_F(SchemaTest, DuplicateNestedKeyIsRejected) {
  const std::string m = ApplyError("outer:\n  gain: 1\n  gain: 2\n");
  EXPECT_THAT(m, StartsWith(std::string(kSource) + ":3: outer.gain: duplicate key"));
}

TEST_F(SchemaTest, DuplicateSectionIsRejected) {
  const std::string m = ApplyError("outer:\n  gain: 1\nnumber: 0\nouter:\n  gain: 2\n");
  EXPECT_THAT(m, StartsWith(std::string(kSource) + ":4: outer: duplicate key"));
}

TEST_F(SchemaTest, SectionGivenAScalarIsRejected) {
  const std::string m = ApplyError("number: 1\nouter: 5\n");
  EXPECT_THAT(m, StartsWith(std::string(kSource) + ":2: outer: expected a mapping of keys"));
  EXPECT_THAT(m, HasSubstr("'5'"));
  EXPECT_THAT(ApplyError("outer:\n  inner: [1, 2]\n"),
              StartsWith(std::string(kSource) + ":2: outer.inner: expected a mapping of keys"));
}

TEST_F(SchemaTest, FieldGivenAMappingIsRejected) {
  EXPECT_THAT(ApplyError("outer:\n  gain:\n    deeper: 1\n"), StartsWith(At(3, "outer.gain")));
}

TEST_F(SchemaTest, NonScalarKeyIsRejected) {
  EXPECT_THAT(ApplyError("number: 1\n? [a, b]\n: 3\n"), HasSubstr("keys must be plain strings"));
  EXPECT_THAT(ApplyError("number: 1\n? [a, b]\n: 3\n"), StartsWith(std::string(kSource) + ":2"));
}

TEST_F(SchemaTest, ApplyDocumentRejectsNonMappingRoot) {
  Config c;
  const Schema s = MakeSchema(&c);
  const std::string m = InputErrorOf([&] { s.ApplyDocument(LoadYamlString("- 1\n- 2\n", kSource), kSource); });
  EXPECT_THAT(m, StartsWith(std::string(kSource) + ":1: expected a YAML mapping"));
}

// --- one-line messages -------------------------------------------------------------------
// A message repeats the user's key or value; whatever bytes those hold, it stays one line.

// True when `m` is a non-empty message without a line break.
bool OneLine(const std::string& m) { return !m.empty() && m.find_first_of("\r\n") == std::string::npos; }

TEST_F(SchemaTest, UnknownKeyWithANewlineGivesAOneLineMessage) {
  const std::string m = ApplyError("number: 1\n\"numb\\ner\": 2\n");
  EXPECT_TRUE(OneLine(m)) << m;
  EXPECT_THAT(m, StartsWith(std::string(kSource) + ":2: unknown key 'numb\\x0Aer'"));
  // The fuzzer's finding: a CR inside a nested key of a pilot file.
  const std::string cr = ApplyError("outer:\n  gain: 1\n  ga\rin: 2\n");
  EXPECT_TRUE(OneLine(cr)) << cr;
  EXPECT_THAT(cr, HasSubstr("unknown key 'outer.ga\\x0Din'"));
}

TEST_F(SchemaTest, KeysAndValuesWithControlBytesGiveOneLineMessages) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"\"a.\\nb\": 1\n", ":1: key 'a.\\x0Ab' contains '.'"},
      {"number: 1\nouter: \"a\\rb\"\n", ":2: outer: expected a mapping of keys, got 'a\\x0Db'"},
      {"number: \"1\\n2\"\n", ":1: number: expected a number in [-10, 10], got '1\\x0A2'"},
      {"mode: \"fa\\u2028st\"\n", ":1: mode: expected one of slow fast, got 'fa\\xE2\\x80\\xA8st'"},
      {"outer:\n  \"in\\tner\": {value: 1}\n", ":2: unknown key 'outer.in\\x09ner'"},
  };
  for (const auto& [text, expected] : cases) {
    const std::string m = ApplyError(text);
    EXPECT_TRUE(OneLine(m)) << m;
    EXPECT_THAT(m, StartsWith(kSource + expected));
  }
}

TEST_F(SchemaTest, OverrideWithControlBytesGivesOneLineMessages) {
  Config c;
  const Schema s = MakeSchema(&c);
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"num\nber=1", "--set num\\x0Aber: unknown key"},
      {"number\r", "--set number\\x0D: expected key=value"},
      {"text=\"a\\\x01\"", "--set text: value is not valid YAML: unknown escape character: \\x01"},
      {"number=\"1\\n2\"", "--set: number: expected a number in [-10, 10], got '1\\x0A2'"},
  };
  for (const auto& [override_text, expected] : cases) {
    const std::string& o = override_text;  // clang 14 cannot capture a structured binding
    const std::string m = InputErrorOf([&] { s.ApplyOverride(o); });
    EXPECT_TRUE(OneLine(m)) << m;
    EXPECT_THAT(m, StartsWith(expected));
  }
}

// --- overrides ---------------------------------------------------------------------------

TEST_F(SchemaTest, OverrideSetsEveryKind) {
  Config c;
  const Schema s = MakeSchema(&c);
  s.ApplyOverride("number=7.5");
  s.ApplyOverride("integer=-4");
  s.ApplyOverride("count=9");
  s.ApplyOverride("flag=true");
  s.ApplyOverride("text=a=b");  // only the first '=' separates key and value
  s.ApplyOverride("mode=fast");
  s.ApplyOverride("vec=[0.5,-0.5,0]");
  s.ApplyOverride("tags=[p, q]");
  s.ApplyOverride("outer.inner.value=0.25");
  EXPECT_DOUBLE_EQ(c.number, 7.5);
  EXPECT_EQ(c.integer, -4);
  EXPECT_EQ(c.count, 9u);
  EXPECT_TRUE(c.flag);
  EXPECT_EQ(c.text, "a=b");
  EXPECT_EQ(c.mode, "fast");
  EXPECT_EQ(c.vec, (std::array<double, 3>{0.5, -0.5, 0.0}));
  EXPECT_EQ(c.tags, (std::vector<std::string>{"p", "q"}));
  EXPECT_DOUBLE_EQ(c.nested, 0.25);
}

TEST_F(SchemaTest, OverrideUnknownKeyIsRejected) {
  Config c;
  const Schema s = MakeSchema(&c);
  const std::string m = InputErrorOf([&] { s.ApplyOverride("nosuch.key=1"); });
  EXPECT_THAT(m, HasSubstr("nosuch.key"));
  EXPECT_THAT(m, HasSubstr("unknown key"));
  EXPECT_THAT(m, Not(HasSubstr("section")));
}

TEST_F(SchemaTest, OverrideOfASectionIsRejected) {
  Config c;
  const Schema s = MakeSchema(&c);
  const std::string m = InputErrorOf([&] { s.ApplyOverride("outer.inner=1"); });
  EXPECT_THAT(m, HasSubstr("outer.inner"));
  EXPECT_THAT(m, HasSubstr("it is a section"));
  EXPECT_THAT(InputErrorOf([&] { s.ApplyOverride("outer={gain: 1}"); }), HasSubstr("it is a section"));
}

TEST_F(SchemaTest, OverrideWithInvalidYamlValueIsRejected) {
  Config c;
  const Schema s = MakeSchema(&c);
  const std::string m = InputErrorOf([&] { s.ApplyOverride("vec=[1, 2"); });
  EXPECT_THAT(m, HasSubstr("vec"));
  EXPECT_THAT(m, HasSubstr("not valid YAML"));
}

TEST_F(SchemaTest, OverrideWithoutEqualsIsRejected) {
  Config c;
  const Schema s = MakeSchema(&c);
  const std::string m = InputErrorOf([&] { s.ApplyOverride("number"); });
  EXPECT_THAT(m, HasSubstr("number"));
  EXPECT_THAT(m, HasSubstr("expected key=value"));
  EXPECT_THAT(InputErrorOf([&] { s.ApplyOverride("=5"); }), HasSubstr("expected key=value"));
  EXPECT_DOUBLE_EQ(c.number, 1.0);
}

TEST_F(SchemaTest, OverrideValuesAreCheckedLikeFileValues) {
  Config c;
  const Schema s = MakeSchema(&c);
  EXPECT_THAT(InputErrorOf([&] { s.ApplyOverride("number=11"); }), HasSubstr("number: expected a number in [-10, 10]"));
  EXPECT_THAT(InputErrorOf([&] { s.ApplyOverride("number=.nan"); }), HasSubstr("finite"));
  EXPECT_THAT(InputErrorOf([&] { s.ApplyOverride("number=.inf"); }), HasSubstr("finite"));
  EXPECT_THAT(InputErrorOf([&] { s.ApplyOverride("number=abc"); }), HasSubstr("number"));
  EXPECT_THAT(InputErrorOf([&] { s.ApplyOverride("number="); }), HasSubstr("number"));
  EXPECT_THAT(InputErrorOf([&] { s.ApplyOverride("vec=[1,2]"); }), HasSubstr("vec: expected a list of 3 numbers"));
  EXPECT_THAT(InputErrorOf([&] { s.ApplyOverride("mode=warp"); }), HasSubstr("mode: expected one of slow fast"));
  EXPECT_THAT(InputErrorOf([&] { s.ApplyOverride("count=-3"); }), HasSubstr("count"));
  EXPECT_DOUBLE_EQ(c.number, 1.0);
  EXPECT_EQ(c.mode, "slow");
}

// --- lookup ------------------------------------------------------------------------------

TEST_F(SchemaTest, FindAndIsSection) {
  Config c;
  const Schema s = MakeSchema(&c);
  ASSERT_NE(s.Find("outer.inner.value"), nullptr);
  EXPECT_EQ(s.Find("outer.inner.value")->key, "outer.inner.value");
  EXPECT_EQ(s.Find("outer"), nullptr);
  EXPECT_EQ(s.Find("nosuch"), nullptr);
  EXPECT_TRUE(s.IsSection("outer"));
  EXPECT_TRUE(s.IsSection("outer.inner"));
  EXPECT_FALSE(s.IsSection("out"));  // a prefix of a name is not a section
  EXPECT_FALSE(s.IsSection("number"));
  EXPECT_EQ(s.fields().size(), 11u);
}

// --- text rules (LoadYamlString) ---------------------------------------------------------

TEST_F(SchemaTest, LoadYamlStringParsesAMapping) {
  const YAML::Node n = LoadYamlString("a: 1\nb: [x, y]\n", kSource);
  ASSERT_TRUE(n.IsMap());
  EXPECT_EQ(n["a"].as<int>(), 1);
  EXPECT_EQ(n["b"].size(), 2u);
}

TEST_F(SchemaTest, TabInIndentationIsRejected) {
  const std::string m = InputErrorOf([] { LoadYamlString("outer:\n\tgain: 1\n", kSource); });
  EXPECT_THAT(m, StartsWith(std::string(kSource) + ":2: tab in indentation"));
  // A tab after leading spaces is still indentation.
  EXPECT_THAT(InputErrorOf([] { LoadYamlString("a: 1\nouter:\n  \tgain: 1\n", kSource); }),
              StartsWith(std::string(kSource) + ":3: tab in indentation"));
}

TEST_F(SchemaTest, TabInsideALineIsAllowed) {
  const YAML::Node n = LoadYamlString("a: 1\t# comment\n", kSource);
  EXPECT_EQ(n["a"].as<int>(), 1);
}

TEST_F(SchemaTest, InvalidUtf8IsRejected) {
  EXPECT_THAT(InputErrorOf([] { LoadYamlString("a: 1\nb: caf\xE9\n", kSource); }),
              StartsWith(std::string(kSource) + ":2: not valid UTF-8"));
  EXPECT_THAT(InputErrorOf([] { LoadYamlString("a: \xFF\n", kSource); }), HasSubstr("not valid UTF-8"));
  // Overlong two-byte encoding of '/'.
  EXPECT_THAT(InputErrorOf([] { LoadYamlString("a: \xC0\xAF\n", kSource); }), HasSubstr("not valid UTF-8"));
  // Truncated sequence at the end of the text.
  EXPECT_THAT(InputErrorOf([] { LoadYamlString("a: 1\n\n\nb: \xE2\x9C", kSource); }),
              StartsWith(std::string(kSource) + ":4: not valid UTF-8"));
  // Lone continuation byte.
  EXPECT_THAT(InputErrorOf([] { LoadYamlString("a: \x80\n", kSource); }), HasSubstr("not valid UTF-8"));
}

TEST_F(SchemaTest, NulByteIsRejected) {
  const std::string text("a: 1\nb: x\0y\n", 12);
  ASSERT_EQ(text.size(), 12u);
  EXPECT_THAT(InputErrorOf([&] { LoadYamlString(text, kSource); }), StartsWith(std::string(kSource) + ":2: NUL byte"));
}

TEST_F(SchemaTest, YamlSyntaxErrorNamesTheLine) {
  const std::string m = InputErrorOf([] { LoadYamlString("a: 1\nb: c: d\ne: 2\n", kSource); });
  EXPECT_THAT(m, StartsWith(std::string(kSource) + ":2: YAML syntax error"));
}

TEST_F(SchemaTest, DeeplyNestedInputIsAnInputErrorNotACrash) {
  const std::string text = "a: " + std::string(100000, '[');
  EXPECT_THAT(InputErrorOf([&] { LoadYamlString(text, kSource); }), StartsWith(std::string(kSource)));
}

// --- files (LoadYamlFile) ----------------------------------------------------------------

TEST_F(SchemaTest, LoadYamlFileReadsAMapping) {
  const std::string path = WriteFile("good.yaml", "number: 2\nouter:\n  gain: 3\n");
  Config c;
  const Schema s = MakeSchema(&c);
  s.ApplyDocument(LoadYamlFile(path, "test"), path);
  EXPECT_DOUBLE_EQ(c.number, 2.0);
  EXPECT_DOUBLE_EQ(c.sibling, 3.0);
}

TEST_F(SchemaTest, ErrorsFromAFileNameThePath) {
  const std::string path = WriteFile("bad.yaml", "number: 2\nouter:\n  gain: 30\n");
  Config c;
  const Schema s = MakeSchema(&c);
  const std::string m = InputErrorOf([&] { s.ApplyDocument(LoadYamlFile(path, "test"), path); });
  EXPECT_THAT(m, StartsWith(path + ":3: outer.gain: expected a number in [0, 5]"));
}

TEST_F(SchemaTest, MissingFileIsRejected) {
  const std::string path = dir_ + "/does-not-exist.yaml";
  const std::string m = InputErrorOf([&] { LoadYamlFile(path, "test"); });
  EXPECT_THAT(m, StartsWith(path + ": cannot open test file"));
}

TEST_F(SchemaTest, EmptyFileIsRejected) {
  const std::string path = WriteFile("empty.yaml", "");
  EXPECT_THAT(InputErrorOf([&] { LoadYamlFile(path, "test"); }), StartsWith(path + ": empty test file"));
  const std::string comments = WriteFile("comments.yaml", "# nothing here\n\n");
  EXPECT_THAT(InputErrorOf([&] { LoadYamlFile(comments, "test"); }), StartsWith(comments + ": empty test file"));
}

TEST_F(SchemaTest, TopLevelListIsRejected) {
  const std::string path = WriteFile("list.yaml", "- number: 1\n- number: 2\n");
  EXPECT_THAT(InputErrorOf([&] { LoadYamlFile(path, "test"); }),
              StartsWith(path + ":1: expected a YAML mapping of keys at the top level"));
  const std::string scalar = WriteFile("scalar.yaml", "just some text\n");
  EXPECT_THAT(InputErrorOf([&] { LoadYamlFile(scalar, "test"); }), HasSubstr("expected a YAML mapping"));
}

TEST_F(SchemaTest, FileOfExactlyOneMebibyteIsAccepted) {
  constexpr std::size_t kMiB = 1 << 20;
  std::string text = "number: 1\n# ";
  text += std::string(kMiB - text.size() - 1, 'x');
  text += "\n";
  ASSERT_EQ(text.size(), kMiB);
  const std::string path = WriteFile("limit.yaml", text);
  const YAML::Node n = LoadYamlFile(path, "test");
  EXPECT_EQ(n["number"].as<int>(), 1);
}

TEST_F(SchemaTest, FileLargerThanOneMebibyteIsRejected) {
  constexpr std::size_t kMiB = 1 << 20;
  std::string text = "number: 1\n# ";
  text += std::string(kMiB - text.size(), 'x');
  text += "\n";
  ASSERT_EQ(text.size(), kMiB + 1);
  const std::string path = WriteFile("big.yaml", text);
  const std::string m = InputErrorOf([&] { LoadYamlFile(path, "test"); });
  EXPECT_THAT(m, StartsWith(path + ": file is 1048577 bytes"));
  EXPECT_THAT(m, HasSubstr("limited to 1 MiB"));
}

TEST_F(SchemaTest, FileTextRulesNameThePathAndLine) {
  const std::string tabs = WriteFile("tabs.yaml", "outer:\n\tgain: 1\n");
  EXPECT_THAT(InputErrorOf([&] { LoadYamlFile(tabs, "test"); }), StartsWith(tabs + ":2: tab in indentation"));
  const std::string latin1 = WriteFile("latin1.yaml", "number: 1\ntext: caf\xE9\n");
  EXPECT_THAT(InputErrorOf([&] { LoadYamlFile(latin1, "test"); }), StartsWith(latin1 + ":2: not valid UTF-8"));
  const std::string nul = WriteFile("nul.yaml", std::string("number: 1\n\0\n", 12));
  EXPECT_THAT(InputErrorOf([&] { LoadYamlFile(nul, "test"); }), StartsWith(nul + ":2: NUL byte"));
  const std::string syntax = WriteFile("syntax.yaml", "number: 1\ntext: 2\nvec: [1, 2\n");
  EXPECT_THAT(InputErrorOf([&] { LoadYamlFile(syntax, "test"); }), HasSubstr(syntax + ":"));
  EXPECT_THAT(InputErrorOf([&] { LoadYamlFile(syntax, "test"); }), HasSubstr("YAML syntax error"));
}

// --- Where -------------------------------------------------------------------------------

TEST_F(SchemaTest, WhereNamesFileAndOneBasedLine) {
  const YAML::Node n = LoadYamlString("a: 1\n\nb: 2\n", kSource);
  EXPECT_EQ(Where("f.yaml", n["a"]), "f.yaml:1");
  EXPECT_EQ(Where("f.yaml", n["b"]), "f.yaml:3");
}

TEST_F(SchemaTest, WhereWithoutAMarkIsJustTheFile) { EXPECT_EQ(Where("f.yaml", YAML::Node(5)), "f.yaml"); }

}  // namespace
}  // namespace dlmsim
