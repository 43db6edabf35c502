// Strict YAML input: every key a file may hold is declared with its type and range; an
// unknown key, a wrong type, a non-finite or out-of-range number is an InputError that names
// the file, the line and the key. `--set key=value` overrides go through the same checks.
#ifndef DLMSIM_CORE_SCHEMA_H_
#define DLMSIM_CORE_SCHEMA_H_

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

namespace dlmsim {

struct SchemaField {
  std::string key;     // dotted path, e.g. "world.box.mass_kg"
  std::string expect;  // human description of what is expected
  // Converts and stores the value; throws InputError(where + ": " + key + ": ...").
  std::function<void(const YAML::Node&, const std::string& where)> apply;
  // The stored value as YAML that `apply` reads back to the same value (doubles to the last
  // bit); a null node for a value left unset (NaN: another file decides). Empty: not written.
  std::function<YAML::Node()> read = nullptr;
};

class Schema {
 public:
  void Number(const std::string& key, double* target, double min, double max);
  void Integer(const std::string& key, std::int64_t* target, std::int64_t min, std::int64_t max);
  void Unsigned(const std::string& key, std::uint64_t* target);
  void Bool(const std::string& key, bool* target);
  void String(const std::string& key, std::string* target);
  void Enum(const std::string& key, std::string* target, const std::vector<std::string>& options);
  void Vec3(const std::string& key, std::array<double, 3>* target, double min, double max);
  void StringList(const std::string& key, std::vector<std::string>* target);
  void Custom(SchemaField field) { fields_.push_back(std::move(field)); }

  // Applies a parsed document (root must be a mapping). `file` names it in errors.
  // Top-level keys in `skip` are left to the caller (e.g. a list it walks itself).
  void ApplyDocument(const YAML::Node& root, const std::string& file, const std::vector<std::string>& skip = {}) const;
  // Applies one "key=value" override; the value is parsed as YAML.
  void ApplyOverride(const std::string& assignment) const;
  // Every key's current value, nested as a document would hold it, in declaration order;
  // unset values are left out. ApplyDocument of it restores the same values.
  YAML::Node Resolved() const;

  const SchemaField* Find(const std::string& key) const;
  bool IsSection(const std::string& prefix) const;  // some key starts with "prefix."
  const std::vector<SchemaField>& fields() const { return fields_; }
  // Where each key was last set from ("file:line" or "--set"), for cross-key checks.
  std::string SourceOf(const std::string& key) const;
  // For a key (or section) this schema does not have: a note that replaces "unknown key"
  // when it returns non-empty text (e.g. that the key belongs to another task).
  void SetUnknownKeyNote(std::function<std::string(const std::string& key)> note) { note_ = std::move(note); }
  // The names valid right under `prefix` ("" for the top level), sorted, comma-separated.
  std::string KeysUnder(const std::string& prefix, const std::vector<std::string>& extra = {}) const;
  // The same names as a sorted list.
  std::vector<std::string> NamesUnder(const std::string& prefix, const std::vector<std::string>& extra = {}) const;

 private:
  void Walk(const YAML::Node& node, const std::string& prefix, const std::string& file,
            const std::vector<std::string>& skip) const;
  static std::string Joined(const std::vector<std::string>& names);
  std::vector<SchemaField> fields_;
  std::function<std::string(const std::string&)> note_;
  mutable std::vector<std::pair<std::string, std::string>> sources_;
  void NoteSource(const std::string& key, const std::string& where) const;
};

// Reads and parses a YAML file with the project's input rules: it must exist, be at most
// 1 MiB, be valid UTF-8 without tabs in indentation, and parse; errors name file and line.
YAML::Node LoadYamlFile(const std::string& path, const char* what);
YAML::Node LoadYamlString(const std::string& text, const std::string& source);

// "file:line" for a node (line 1-based), or just the file when the node has no mark.
std::string Where(const std::string& file, const YAML::Node& node);

}  // namespace dlmsim

#endif  // DLMSIM_CORE_SCHEMA_H_
