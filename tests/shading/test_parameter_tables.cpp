// Each layer kind's parameter table (the comment at the top of its header: key, default,
// meaning) against the keys its read_params reads. A key read but not documented, or documented
// but not read, fails here; Mitsuba 3 generates its plugin docs from one table for the same
// reason. The keys read are collected by reading an empty object (every reader asks for its key
// whether or not it is there); the documented ones are the quoted names in the table's second
// column.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>

#include "core/json_reader.h"
#include "shading/layer.h"

namespace tl {
namespace {

namespace fs = std::filesystem;

std::string read_text(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The header under src/shading/ whose struct has kType = "type".
fs::path header_of(const std::string& type) {
  const std::string needle = "kType = \"" + type + "\"";
  for (const auto& entry : fs::directory_iterator(fs::path(TL_SOURCE_DIR) / "src" / "shading"))
    if (entry.path().extension() == ".h" &&
        read_text(entry.path()).find(needle) != std::string::npos)
      return entry.path();
  return {};
}

// The quoted keys of the table in the header's leading comment: lines "//   name   "key"   …".
std::set<std::string> documented_keys(const fs::path& header) {
  std::set<std::string> keys;
  std::istringstream lines(read_text(header));
  const std::regex row(R"re(^//   [a-z_]+\s+"([a-z_]+)"\s)re");
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("//", 0) != 0) break;  // the table is in the leading comment
    std::smatch m;
    if (std::regex_search(line, m, row)) keys.insert(m[1]);
  }
  return keys;
}

std::set<std::string> read_keys(const std::string& type) {
  const nlohmann::json empty = nlohmann::json::object();
  JsonReader r(empty, "layers.0", "scene.json");
  LayerKind kind;
  read_layer_kind(type, r, kind, LayerReadContext{});
  return r.known_keys();
}

std::string joined(const std::set<std::string>& keys) {
  std::string out;
  for (const std::string& k : keys) out += (out.empty() ? "" : ", ") + k;
  return out.empty() ? "none" : out;
}

TEST(ParameterTables, EveryLayerKindDocumentsExactlyTheKeysItReads) {
  ASSERT_GE(layer_type_names().size(), 8u);
  for (const std::string& type : layer_type_names()) {
    const fs::path header = header_of(type);
    ASSERT_FALSE(header.empty()) << "no header under src/shading/ defines kType \"" << type << "\"";
    const std::set<std::string> read = read_keys(type), documented = documented_keys(header);
    std::set<std::string> undocumented, unread;
    for (const std::string& k : read)
      if (!documented.count(k)) undocumented.insert(k);
    for (const std::string& k : documented)
      if (!read.count(k)) unread.insert(k);
    EXPECT_TRUE(undocumented.empty())
        << header.filename() << ": read but not in the table: " << joined(undocumented);
    EXPECT_TRUE(unread.empty()) << header.filename()
                                << ": in the table but not read: " << joined(unread);
  }
}

// The table parser on a made-up header: it must find the rows, and only in the leading comment.
TEST(ParameterTables, TheTableParserFindsRowsOfTheLeadingComment) {
  const fs::path file = fs::temp_directory_path() / "tl_parameter_table_test.h";
  std::ofstream(file) << "// x.h — a kind.\n//\n//   parameter  JSON key  default  meaning\n"
                         "//   width      \"width\"   1        how wide\n"
                         "//   colour     \"color\"   red      what colour\n"
                         "#pragma once\n//   later      \"later\"   0        not in the table\n";
  EXPECT_EQ(documented_keys(file), (std::set<std::string>{"width", "color"}));
  fs::remove(file);
}

}  // namespace
}  // namespace tl
