// json_reader.h — reads parameters from a JSON object with errors that name the key path.
//
//   JsonReader r(json, "refine", "seg.json");
//   r.number("accuracy", params.accuracy, 0, 1);     // "seg.json:refine.accuracy: expected a
//   r.integer("max_iterations", params.max_iterations, 0, 64);  // number in (0, 1], got "x""
//   r.finish();  // an unknown key is an error, with a "did you mean" hint
//
// Every reader leaves the value untouched when the key is absent (the caller's default).
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace tl {

class JsonReader {
 public:
  JsonReader(const nlohmann::json& object, std::string path, std::string file);

  void number(const char* key, double& out, double min, double max, bool min_exclusive = false);
  // "auto" (leaves `out` empty) or a number in the range.
  void number_or_auto(const char* key, std::optional<double>& out, double min, double max,
                      bool min_exclusive = false);
  void integer(const char* key, int& out, long long min, long long max);
  void boolean(const char* key, bool& out);
  // "auto" (leaves `out` empty), true or false.
  void boolean_or_auto(const char* key, std::optional<bool>& out);
  void string(const char* key, std::string& out, const std::vector<std::string>& allowed = {});
  // A string, or a number kept as its shortest exact text ("1", "0.25"): a time step.
  void string_or_number(const char* key, std::string& out);
  // A string, or an object of strings kept as "key=value,key=value" (keys in sorted order):
  // field.components' two forms.
  void string_or_string_map(const char* key, std::string& out);
  // `allowed` empty: any strings.
  void string_list(const char* key, std::vector<std::string>& out,
                   const std::vector<std::string>& allowed);
  void number_list(const char* key, std::vector<double>& out, std::size_t count);
  // A nested object ({} when absent).
  JsonReader object(const char* key);
  // Whether the key is present; asking does not make it known (finish() still refuses it).
  bool has(const char* key) const;
  bool has_object(const char* key) const;  // present and a JSON object
  // Marks a key as read by the caller itself (a value it takes from the JSON directly, such as
  // a list of layers), so that finish() accepts it.
  void accept(const char* key) { known_.insert(key); }

  // Throws for the first key that no reader asked for.
  void finish() const;

  const std::string& path() const { return path_; }
  // The keys asked for so far (read, or accepted): on an empty object, every key a reader
  // function reads (tests/shading/test_parameter_tables.cpp holds them against the docs).
  const std::set<std::string>& known_keys() const { return known_; }

 private:
  const nlohmann::json* object_;
  nlohmann::json empty_;
  std::string path_, file_;
  std::set<std::string> known_;

  // The value of `key` or null; `read` (every value reader) marks the key as known.
  const nlohmann::json* lookup(const char* key) const;
  const nlohmann::json* find(const char* key);
  [[noreturn]] void fail(const char* key, const std::string& what,
                         const std::string& fix = "") const;
};

// Deeper JSON is refused (a scene nests a handful of levels).
inline constexpr int kMaxJsonDepth = 512;

// Parses a JSON file; a syntax error names the file, line and column; nesting deeper than
// kMaxJsonDepth and numbers beyond double's range are InputErrors too.
nlohmann::json parse_json_file(const std::string& path);
// The same for text already read (`file` names it in errors).
nlohmann::json parse_json_text(const std::string& text, const std::string& file);
// A value given on the command line (--set key=VALUE): its JSON, or the text itself as a
// string when it is not JSON (an out-of-range number stays text, so the key's reader refuses
// it by name); nesting deeper than kMaxJsonDepth is an InputError naming `where`.
nlohmann::json parse_json_value_or_text(const std::string& text, const std::string& where);

// The closest of `candidates` to `word` by edit distance ("" when none is close).
std::string closest_word(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace tl
