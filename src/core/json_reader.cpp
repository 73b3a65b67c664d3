#include "core/json_reader.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "core/error.h"
#include "core/input_file.h"

namespace tl {
namespace {

std::string describe(const nlohmann::json& v) {
  std::string s = v.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  if (s.size() > 40) s = s.substr(0, 37) + "...";
  return s;
}

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

std::string fmt_number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

}  // namespace

std::string closest_word(const std::string& word, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t best_d = std::max<std::size_t>(2, word.size() / 3) + 1;
  for (const std::string& c : candidates) {
    const std::size_t d = edit_distance(word, c);
    if (d < best_d) best_d = d, best = c;
  }
  return best;
}

JsonReader::JsonReader(const nlohmann::json& object, std::string path, std::string file)
    : object_(&object), path_(std::move(path)), file_(std::move(file)) {
  if (!object.is_object() && !object.is_null())
    throw InputError(file_, path_.empty() ? "top level" : path_,
                     "expected an object, got " + describe(object), "");
}

const nlohmann::json* JsonReader::lookup(const char* key) const {
  if (!object_->is_object()) return nullptr;
  const auto it = object_->find(key);
  return it == object_->end() ? nullptr : &*it;
}

const nlohmann::json* JsonReader::find(const char* key) {
  accept(key);
  return lookup(key);
}

bool JsonReader::has(const char* key) const {
  return lookup(key) != nullptr;
}

bool JsonReader::has_object(const char* key) const {
  const nlohmann::json* v = lookup(key);
  return v && v->is_object();
}

void JsonReader::fail(const char* key, const std::string& what, const std::string& fix) const {
  throw InputError(file_, path_.empty() ? key : path_ + "." + key, what, fix);
}

void JsonReader::number(const char* key, double& out, double min, double max, bool min_exclusive) {
  const nlohmann::json* v = find(key);
  if (!v) return;
  const std::string range =
      std::string(min_exclusive ? "(" : "[") + fmt_number(min) + ", " + fmt_number(max) + "]";
  if (!v->is_number()) fail(key, "expected a number in " + range + ", got " + describe(*v));
  const double x = v->get<double>();
  if (!std::isfinite(x) || x < min || x > max || (min_exclusive && x == min))
    fail(key, "expected a number in " + range + ", got " + describe(*v));
  out = x;
}

void JsonReader::number_or_auto(const char* key, std::optional<double>& out, double min, double max,
                                bool min_exclusive) {
  const nlohmann::json* v = find(key);
  if (!v) return;
  if (v->is_string() && v->get<std::string>() == "auto") {
    out.reset();
    return;
  }
  const std::string range =
      std::string(min_exclusive ? "(" : "[") + fmt_number(min) + ", " + fmt_number(max) + "]";
  const double x = v->is_number() ? v->get<double>() : NAN;
  if (!std::isfinite(x) || x < min || x > max || (min_exclusive && x == min))
    fail(key, "expected \"auto\" or a number in " + range + ", got " + describe(*v));
  out = x;
}

void JsonReader::integer(const char* key, int& out, long long min, long long max) {
  const nlohmann::json* v = find(key);
  if (!v) return;
  const std::string what = min == 1   ? "a positive integer"
                           : min == 0 ? "a non-negative integer"
                                      : "an integer";
  const std::string range = " (at most " + std::to_string(max) + ")";
  if (!v->is_number_integer()) fail(key, "expected " + what + range + ", got " + describe(*v));
  const long long x = v->get<long long>();
  if (x < min || x > max) fail(key, "expected " + what + range + ", got " + describe(*v));
  out = static_cast<int>(x);
}

void JsonReader::boolean(const char* key, bool& out) {
  const nlohmann::json* v = find(key);
  if (!v) return;
  if (!v->is_boolean()) fail(key, "expected true or false, got " + describe(*v));
  out = v->get<bool>();
}

void JsonReader::boolean_or_auto(const char* key, std::optional<bool>& out) {
  const nlohmann::json* v = find(key);
  if (!v) return;
  if (v->is_string() && v->get<std::string>() == "auto") {
    out.reset();
    return;
  }
  if (!v->is_boolean()) fail(key, "expected true, false or \"auto\", got " + describe(*v));
  out = v->get<bool>();
}

void JsonReader::string(const char* key, std::string& out,
                        const std::vector<std::string>& allowed) {
  const nlohmann::json* v = find(key);
  if (!v) return;
  if (!v->is_string()) fail(key, "expected a string, got " + describe(*v));
  const std::string s = v->get<std::string>();
  if (!allowed.empty() && std::find(allowed.begin(), allowed.end(), s) == allowed.end()) {
    std::string list;
    for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
    const std::string hint = closest_word(s, allowed);
    fail(key, "expected one of " + list + ", got \"" + s + "\"",
         hint.empty() ? "" : "did you mean \"" + hint + "\"?");
  }
  out = s;
}

void JsonReader::string_or_number(const char* key, std::string& out) {
  const nlohmann::json* v = find(key);
  if (!v) return;
  if (v->is_string()) {
    out = v->get<std::string>();
  } else if (v->is_number()) {
    char text[32];
    std::snprintf(text, sizeof text, "%.17g", v->get<double>());
    out = text;
  } else {
    fail(key, "expected a number or a string, got " + describe(*v));
  }
}

void JsonReader::string_or_string_map(const char* key, std::string& out) {
  const nlohmann::json* v = find(key);
  if (!v) return;
  if (v->is_string()) {
    out = v->get<std::string>();
    return;
  }
  if (!v->is_object() || v->empty())
    fail(key, "expected a string or an object of strings, got " + describe(*v));
  std::string joined;
  for (const auto& [k, value] : v->items()) {
    if (!value.is_string()) fail(key, "the value of \"" + k + "\" is not a string");
    joined += (joined.empty() ? "" : ",") + k + "=" + value.get<std::string>();
  }
  out = joined;
}

void JsonReader::string_list(const char* key, std::vector<std::string>& out,
                             const std::vector<std::string>& allowed) {
  const nlohmann::json* v = find(key);
  if (!v) return;
  if (!v->is_array() || v->empty())
    fail(key, "expected a non-empty list of strings, got " + describe(*v));
  std::vector<std::string> values;
  for (const auto& e : *v) {
    if (!e.is_string()) fail(key, "expected a list of strings, got " + describe(*v));
    const std::string s = e.get<std::string>();
    if (!allowed.empty() && std::find(allowed.begin(), allowed.end(), s) == allowed.end()) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      const std::string hint = closest_word(s, allowed);
      fail(key, "\"" + s + "\" is not one of " + list,
           hint.empty() ? "" : "did you mean \"" + hint + "\"?");
    }
    values.push_back(s);
  }
  out = values;
}

void JsonReader::number_list(const char* key, std::vector<double>& out, std::size_t count) {
  const nlohmann::json* v = find(key);
  if (!v) return;
  if (!v->is_array() || v->size() != count)
    fail(key, "expected a list of " + std::to_string(count) + " numbers, got " + describe(*v));
  std::vector<double> values;
  for (const auto& e : *v) {
    if (!e.is_number() || !std::isfinite(e.get<double>()))
      fail(key, "expected a list of " + std::to_string(count) + " numbers, got " + describe(*v));
    values.push_back(e.get<double>());
  }
  out = values;
}

JsonReader JsonReader::object(const char* key) {
  const nlohmann::json* v = find(key);
  const std::string sub = path_.empty() ? key : path_ + "." + key;
  if (!v) return JsonReader(empty_, sub, file_);
  if (!v->is_object()) fail(key, "expected an object, got " + describe(*v));
  return JsonReader(*v, sub, file_);
}

void JsonReader::finish() const {
  if (!object_->is_object()) return;
  const std::vector<std::string> known(known_.begin(), known_.end());
  for (const auto& [key, value] : object_->items()) {
    if (known_.count(key)) continue;
    const std::string hint = closest_word(key, known);
    std::string list;
    for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
    throw InputError(file_, path_.empty() ? key : path_ + "." + key, "unknown key",
                     hint.empty() ? "known keys here: " + list : "did you mean \"" + hint + "\"?");
  }
}

namespace {

// Line and column of byte `at` of `text`, as "line L, column C".
std::string line_and_column(const std::string& text, std::size_t at) {
  at = std::min(at, text.size());
  const std::size_t line =
      1 + static_cast<std::size_t>(
              std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
  const std::size_t nl = text.rfind('\n', at ? at - 1 : 0);
  const std::size_t column = nl == std::string::npos ? at + 1 : at - nl;
  return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

// Thrown by the parser's callback beyond kMaxJsonDepth.
struct TooDeep {};

// The depth is limited before the document is built: nothing a scene means nests deeper,
// and a document nested 100 000 deep overflows the stack of whatever walks it later.
bool limit_depth(int depth, nlohmann::json::parse_event_t, nlohmann::json&) {
  if (depth > kMaxJsonDepth) throw TooDeep{};
  return true;
}

[[noreturn]] void fail_too_deep(const std::string& file) {
  throw InputError(file, "", "nested deeper than " + std::to_string(kMaxJsonDepth) + " levels",
                   "a scene nests a few levels; check the file was not generated wrongly");
}

}  // namespace

nlohmann::json parse_json_text(const std::string& text, const std::string& file) {
  try {
    return nlohmann::json::parse(text, limit_depth);
  } catch (const TooDeep&) {
    fail_too_deep(file);
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(file, line_and_column(text, e.byte ? e.byte - 1 : 0), "invalid JSON",
                     "check commas, quotes and brackets near there");
  } catch (const nlohmann::json::out_of_range&) {
    // 406: a number beyond double's range (1e400); the parser gives no position.
    throw InputError(file, "", "a number too large for a double (beyond ±1.8e308)",
                     "write the number within range");
  } catch (const nlohmann::json::exception& e) {
    throw InputError(file, "", std::string("cannot parse the JSON: ") + e.what(), "");
  }
}

nlohmann::json parse_json_value_or_text(const std::string& text, const std::string& where) {
  try {
    nlohmann::json value = nlohmann::json::parse(text, limit_depth, false);
    return value.is_discarded() ? nlohmann::json(text) : value;
  } catch (const TooDeep&) {
    fail_too_deep(where);
  }
}

nlohmann::json parse_json_file(const std::string& path) {
  require_regular_file(path);  // a FIFO would block the open below
  std::ifstream in(path);
  if (!in) throw InputError(path, "", "cannot open the file", "check the path and permissions");
  std::stringstream text;
  text << in.rdbuf();
  return parse_json_text(text.str(), path);
}

}  // namespace tl
