#include "pipeline/provenance.h"

#include <filesystem>
#include <fstream>

#include "core/error.h"
#include "core/hash.h"
#include "core/json_reader.h"
#include "scene/scene_file.h"
#include "segmentation/cache.h"

namespace fs = std::filesystem;

namespace tl {

nlohmann::json describe_input_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  uint64_t h = fnv1a(nullptr, 0);
  std::uintmax_t bytes = 0;
  std::vector<char> buffer(1 << 20);
  while (in) {
    in.read(buffer.data(), static_cast<std::streamsize>(buffer.size()));
    const auto n = static_cast<std::size_t>(in.gcount());
    h = fnv1a(buffer.data(), n, h), bytes += n;
  }
  return {{"file", fs::absolute(path).lexically_normal().string()},
          {"bytes", bytes},
          {"fnv1a", in.bad() ? std::string("unreadable") : hex64(h)}};
}

std::string render_provenance(const PreparedScene& prepared, const BuildInfo& build) {
  const SceneDesc& scene = prepared.scene;
  const FieldDigest digest = field_digest(prepared);
  nlohmann::json j;
  j["tensorloom"] = {{"version", build.version}, {"revision", build.revision}, {"isa", build.isa}};
  const std::string path =
      scene.path.empty() ? std::string() : fs::absolute(scene.path).lexically_normal().string();
  j["scene"] = {{"path", path},
                {"hash", scene.hash},
                // null for a scene built in code (examples/minimal.cpp): nothing to read again
                {"resolved", scene.resolved.empty() ? nlohmann::json()
                                                    : parse_json_text(scene.resolved, scene.path)}};
  // The digest, not the field's origin: that names the file as the scene's path reached it
  // (relative or absolute), and the inputs name it already.
  j["field"] = {{"digest", hex64(digest.hash)}};
  if (!prepared.field_given.empty()) j["field"]["given"] = prepared.field_given;
  j["inputs"] = nlohmann::json::array();
  if (!scene.path.empty() && fs::is_regular_file(scene.path))
    j["inputs"].push_back(describe_input_file(scene.path));
  // (The scene's field file is no input when a field was given in its place, nor when the
  // field file was given as the scene.)
  if (prepared.field_given.empty() && !scene.field.file.empty() && scene.field.file != scene.path &&
      fs::is_regular_file(scene.field.file))
    j["inputs"].push_back(describe_input_file(scene.field.file));
  j["cache"] = {{"segmentation", segmentation_cache_key(digest, scene.segmentation)}};
  return j.dump();
}

namespace {

// What differs between the inputs and build recorded and those of now, in sentences.
std::vector<std::string> changes_since(const nlohmann::json& recorded, const BuildInfo& build) {
  std::vector<std::string> changes;
  for (const nlohmann::json& input : recorded.at("inputs")) {
    const std::string file = input.at("file").get<std::string>();
    if (!fs::is_regular_file(file)) {
      changes.push_back("input " + file + " is gone");
      continue;
    }
    const nlohmann::json now = describe_input_file(file);
    if (now.at("bytes") != input.at("bytes") || now.at("fnv1a") != input.at("fnv1a"))
      changes.push_back("input " + file + " has changed since the render (" +
                        input.at("bytes").dump() + " bytes then, " + now.at("bytes").dump() +
                        " now)");
  }
  const nlohmann::json& then = recorded.at("tensorloom");
  const std::pair<const char*, const std::string*> now[] = {
      {"version", &build.version}, {"revision", &build.revision}, {"isa", &build.isa}};
  for (const auto& [key, value] : now)
    if (then.at(key).get<std::string>() != *value)
      changes.push_back(std::string("rendered by another build (") + key + " " +
                        then.at(key).get<std::string>() + ")");
  return changes;
}

}  // namespace

RecordedRender recorded_render(const std::string& file, const std::string& provenance,
                               const BuildInfo& build) {
  if (provenance.empty())
    throw InputError(file, "tensorloom:provenance", "the file says nothing of how it was made",
                     "render it again from its scene (files written before renders recorded it "
                     "carry none)");
  const nlohmann::json j = parse_json_text(provenance, file);
  try {
    RecordedRender r;
    const std::string path = j.at("scene").at("path").get<std::string>();
    if (j.at("scene").at("resolved").is_null())
      throw InputError(file, "tensorloom:provenance", "its scene was made in code, not read",
                       "run the program that made it again");
    if (j.at("field").contains("given"))
      throw InputError(file, "tensorloom:provenance",
                       "its field was given in memory (" +
                           j.at("field").at("given").get<std::string>() +
                           "), not read from the scene",
                       "run the program that made it again, or write the field to a .vtu and "
                       "name it in the scene's field.file");
    r.scene = read_scene(j.at("scene").at("resolved"), path.empty() ? file : path);
    r.changes = changes_since(j, build);
    return r;
  } catch (const nlohmann::json::exception& e) {
    throw InputError(file, "tensorloom:provenance", std::string("malformed: ") + e.what(),
                     "render it again from its scene");
  }
}

std::string without_crop(const std::string& provenance) {
  if (provenance.empty()) return provenance;
  nlohmann::json j = parse_json_text(provenance, "a crop's provenance");
  nlohmann::json& resolved = j["scene"]["resolved"];
  if (resolved.contains("film") && resolved["film"].is_object()) resolved["film"].erase("crop");
  const std::string text = resolved.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  j["scene"]["hash"] = hex64(fnv1a(text.data(), text.size()));  // as read_scene hashes it
  return j.dump();
}

}  // namespace tl
