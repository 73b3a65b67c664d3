#include "sources/pvd_reader.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <map>

#include "core/error.h"
#include "sources/xml_lite.h"

namespace tl {

std::vector<CollectionStep> read_pvd(const std::vector<char>& bytes, const std::string& file) {
  const XmlDocument doc = parse_xml(bytes, file);
  const XmlElement& root = *doc.root;
  const std::string where = "<" + root.name + "> (line " + std::to_string(root.line) + ")";
  const std::string* type = root.attribute("type");
  const XmlElement* collection = root.child("Collection");
  if (root.name != "VTKFile" || !type || *type != "Collection" || !collection)
    throw InputError(file, where, "not a VTK collection (<VTKFile type=\"Collection\">)",
                     "give a .pvd file");
  // time → (part → file): a map keeps the steps in increasing time, the parts in order.
  std::map<double, std::map<double, std::string>> steps;
  const std::filesystem::path dir = std::filesystem::path(file).parent_path();
  for (const XmlElement* e : collection->children_named("DataSet")) {
    const std::string at = "<DataSet> (line " + std::to_string(e->line) + ")";
    const auto number = [&](const char* key) {
      const auto text = e->number_attribute(key);
      double v = 0;
      if (!text) return v;
      const auto [end, ec] = std::from_chars(text->data(), text->data() + text->size(), v);
      if (ec != std::errc() || end != text->data() + text->size() || !std::isfinite(v))
        throw InputError(file, at,
                         std::string(key) + " must be a number, found '" + std::string(*text) + "'",
                         "repair the collection");
      return v;
    };
    const std::string* name = e->attribute("file");
    if (!name || name->empty())
      throw InputError(file, at, "a DataSet without a file attribute", "name each dataset's file");
    const double time = number("timestep"), part = number("part");
    auto& parts = steps[time];
    if (parts.count(part))
      throw InputError(
          file, at,
          "two datasets for the same time step and part (" + parts[part] + ", " + *name + ")",
          "give each part of a step its own part number");
    parts[part] = (dir / *name).lexically_normal().string();
  }
  if (steps.empty()) throw InputError(file, where, "the collection lists no <DataSet>", "");
  std::vector<CollectionStep> out;
  for (const auto& [time, parts] : steps) {
    CollectionStep step{time, {}};
    for (const auto& [part, path] : parts) step.files.push_back(path);
    out.push_back(std::move(step));
  }
  return out;
}

}  // namespace tl
