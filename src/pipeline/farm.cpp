#include "pipeline/farm.h"
#include "pipeline/provenance.h"

#include <fmt/core.h>
#include <sys/stat.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/file_names.h"
#include "core/image_files.h"
#include "core/json_reader.h"
#include "core/output_kinds.h"
#include "output/exr_reader.h"
#include "output/exr_writer.h"
#include "output/preview_writer.h"

namespace fs = std::filesystem;

namespace tl {
namespace {

// A word for a POSIX shell: single-quoted, embedded quotes closed and escaped.
std::string quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

void write_script(const fs::path& path, const std::string& text) {
  write_file_atomically(path.string(), [&](std::ostream& o) { o << text; });
  fs::permissions(path, fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec |
                            fs::perms::others_read | fs::perms::others_exec);
}

std::string resolved(const std::string& dir, const std::string& file) {
  return fs::path(file).is_absolute() ? file : (fs::path(dir) / file).string();
}

}  // namespace

std::vector<PixelRect> farm_crops(int width, int height, int tasks, int band_rows) {
  // Bands as evenly as whole bands allow: crop k holds bands [k·B/n, (k+1)·B/n).
  const long long bands = (height + band_rows - 1) / band_rows;
  const long long n = std::clamp<long long>(tasks, 1, bands);
  std::vector<PixelRect> crops;
  for (long long k = 0; k < n; ++k) {
    const int b0 = static_cast<int>(k * bands / n), b1 = static_cast<int>((k + 1) * bands / n);
    crops.push_back({0, b0 * band_rows, width, std::min(height, b1 * band_rows)});
  }
  return crops;
}

std::string farm_crop_file(const std::string& dir, std::size_t k, const std::string& extension) {
  return (fs::path(dir) / "crops" / fmt::format("crop-{:04d}{}", k, extension)).string();
}

std::vector<std::string> farm_preview_extensions(const std::vector<std::string>& outputs) {
  std::vector<std::string> out;
  for (const std::string& o : outputs) {
    const std::optional<OutputKind> kind = output_kind(o);
    if (!kind || !output_format(*kind).preview) continue;
    const std::string e = output_format(*kind).extension;
    if (std::find(out.begin(), out.end(), e) == out.end()) out.push_back(e);
  }
  return out;
}

namespace {

// The kind of an output an assembly writes (EXR or a preview); InputError for any other.
OutputKind assembly_kind(const std::string& o) {
  const std::optional<OutputKind> kind = output_kind(o);
  if (!kind || !output_format(*kind).assembles)
    throw InputError("", "-o " + o, "not a kind an assembly writes", assembly_kinds_help());
  return *kind;
}

}  // namespace

std::vector<std::string> assembly_outputs(const std::vector<std::string>& outputs,
                                          const std::string& scene_path, bool annotations) {
  std::vector<std::string> out = outputs;
  std::erase_if(out, [](const std::string& o) {  // figures come from the scene, not from crops
    const std::optional<OutputKind> kind = output_kind(o);
    return kind && output_format(*kind).page;
  });
  if (out.empty())
    throw InputError(scene_path, "output.files", "nothing an assembly can write",
                     "give -o poster.exr (and -o poster.png)");
  for (const std::string& o : out)
    if (assembly_kind(o) != OutputKind::kExr && annotations)
      throw InputError(scene_path, "annotations",
                       "an assembled preview has no annotations (" + o + ")",
                       "assemble the EXR, and render the figure pages from the scene");
  return out;
}

namespace {

// The crop files (crops/crop-NNNN.*) an earlier farm in `dir` left; returns how many.
int remove_old_crops(const std::string& dir) {
  int removed = 0;
  std::error_code ec;
  for (fs::directory_iterator it(fs::path(dir) / "crops", ec), end; !ec && it != end;
       it.increment(ec)) {
    const std::string name = it->path().filename().string();
    std::error_code rm;
    if (name.rfind("crop-", 0) == 0 && fs::remove(it->path(), rm)) ++removed;
  }
  return removed;
}

}  // namespace

int write_farm(const std::string& dir, const FarmManifest& m) {
  std::error_code ec;
  const int removed = remove_old_crops(dir);
  fs::create_directories(fs::path(dir) / "crops", ec);
  fs::create_directories(fs::path(dir) / "logs", ec);
  if (ec || !fs::is_directory(dir))
    throw InputError(dir, "", "cannot create the farm folder", "check the path and permissions");
  nlohmann::json j;
  j["scene"] = m.scene;
  j["overrides"] = m.overrides;
  j["tensorloom"] = m.tensorloom;
  j["cache_dir"] = m.cache_dir;
  j["width"] = m.width, j["height"] = m.height, j["band_rows"] = m.band_rows;
  j["threads"] = m.threads;
  j["scene_hash"] = m.scene_hash;
  j["render_identity"] = m.render_identity;
  j["outputs"] = m.outputs;
  for (const PixelRect& c : m.crops) j["crops"].push_back({c.x0, c.y0, c.x1, c.y1});
  write_file_atomically((fs::path(dir) / "farm.json").string(),
                        [&](std::ostream& o) { o << j.dump(2) << "\n"; });

  const std::string abs_dir = fs::absolute(dir).lexically_normal().string();
  std::string sets;
  for (const std::string& o : m.overrides) sets += " --set " + quoted(o);
  std::string cases;
  for (std::size_t k = 0; k < m.crops.size(); ++k) {
    const PixelRect& c = m.crops[k];
    cases += fmt::format("  {}) crop={},{},{},{} ;;\n", k, c.x0, c.y0, c.x1, c.y1);
  }
  // Previews are assembled from preview crops: encoded from the render's full-precision
  // colour, as the single render's are, not from the EXR's half colour.
  std::string previews;
  for (const std::string& e : farm_preview_extensions(m.outputs))
    previews += " -o \"$name" + e + "\"";
  const std::size_t n = m.crops.size();
  write_script(fs::path(dir) / "task.sh",
               fmt::format(R"SH(#!/bin/sh
# Renders crop K of the farm (0 … {last}): tensorloom render with the scene's overrides and
# --crop, into crops/crop-K.exr (written under its name only when complete).
#   task.sh K
set -eu
k=$1
case "$k" in
{cases}  *) echo "task.sh: no crop $k (0 … {last})" >&2; exit 2 ;;
esac
name="{dir}/crops/crop-$(printf %04d "$k")"
exec {tl} render {scene}{sets} --crop "$crop" --threads {threads} \
  --cache-dir {cache} --quiet -o "$name.exr"{previews}
)SH",
                           fmt::arg("last", n - 1), fmt::arg("cases", cases),
                           fmt::arg("tl", quoted(m.tensorloom)), fmt::arg("scene", quoted(m.scene)),
                           fmt::arg("sets", sets), fmt::arg("threads", m.threads),
                           fmt::arg("cache", quoted(m.cache_dir)), fmt::arg("dir", abs_dir),
                           fmt::arg("previews", previews)));
  write_script(fs::path(dir) / "run-local.sh",
               fmt::format(R"SH(#!/bin/sh
# The farm without Slurm: every task on this machine, JOBS at a time (default 1), then the
# assembly. The same tasks and the same assembly as submit.sh.
#   run-local.sh [JOBS]
set -eu
here=$(cd "$(dirname "$0")" && pwd)
jobs=${{1:-1}}
seq 0 {last} | xargs -P "$jobs" -n 1 "$here/task.sh"
exec {tl} assemble "$here"
)SH",
                           fmt::arg("last", n - 1), fmt::arg("tl", quoted(m.tensorloom))));
  write_script(
      fs::path(dir) / "farm.sbatch",
      fmt::format(
          R"SH(#!/bin/sh
#SBATCH --job-name=tensorloom-crops
#SBATCH --array=0-{last}
#SBATCH --output={dir}/logs/crop-%a.log
{cpus}# One crop per array task (task.sh says which).
exec {dir}/task.sh "$SLURM_ARRAY_TASK_ID"
)SH",
          fmt::arg("last", n - 1), fmt::arg("dir", abs_dir),
          fmt::arg("cpus", m.threads > 0 ? fmt::format("#SBATCH --cpus-per-task={}\n", m.threads)
                                         : std::string())));
  write_script(fs::path(dir) / "assemble.sbatch",
               fmt::format(R"SH(#!/bin/sh
#SBATCH --job-name=tensorloom-assemble
#SBATCH --output={dir}/logs/assemble.log
# The crops into the final image, streamed band by band (bounded memory).
exec {tl} assemble {dir}
)SH",
                           fmt::arg("dir", abs_dir), fmt::arg("tl", quoted(m.tensorloom))));
  write_script(fs::path(dir) / "submit.sh", fmt::format(R"SH(#!/bin/sh
# Submits the crops as a job array and the assembly as a job that starts only when every
# crop succeeded. Prints both job ids.
set -eu
crops=$(sbatch --parsable {dir}/farm.sbatch)
assemble=$(sbatch --parsable --dependency=afterok:"${{crops%%;*}}" {dir}/assemble.sbatch)
echo "crops job $crops, assembly job $assemble"
)SH",
                                                        fmt::arg("dir", abs_dir)));
  return removed;
}

FarmManifest read_farm_manifest(const std::string& dir) {
  const std::string file = (fs::path(dir) / "farm.json").string();
  if (!fs::is_regular_file(file))
    throw InputError(file, "", "no farm manifest here",
                     "run tensorloom farm SCENE --out DIR first");
  const nlohmann::json j = parse_json_file(file);
  FarmManifest m;
  try {
    m.scene = j.at("scene").get<std::string>();
    m.overrides = j.at("overrides").get<std::vector<std::string>>();
    m.tensorloom = j.at("tensorloom").get<std::string>();
    m.cache_dir = j.at("cache_dir").get<std::string>();
    m.width = j.at("width").get<int>(), m.height = j.at("height").get<int>();
    m.band_rows = j.at("band_rows").get<int>();
    m.threads = j.at("threads").get<int>();
    m.scene_hash = j.at("scene_hash").get<std::string>();
    m.render_identity = j.value("render_identity", std::string());
    m.outputs = j.at("outputs").get<std::vector<std::string>>();
    for (const auto& c : j.at("crops")) {
      const auto v = c.get<std::vector<int>>();
      if (v.size() != 4) throw std::invalid_argument("a crop is four numbers");
      m.crops.push_back({v[0], v[1], v[2], v[3]});
    }
  } catch (const std::exception& e) {
    throw InputError(file, "", std::string("malformed manifest: ") + e.what(),
                     "write it again with tensorloom farm");
  }
  if (m.crops.empty() || m.band_rows < 1)
    throw InputError(file, "crops", "no crops", "write it again with tensorloom farm");
  if (m.render_identity.empty())
    throw InputError(file, "render_identity",
                     "written by an older tensorloom: its crops cannot be checked",
                     "write the farm again with tensorloom farm, and render its tasks");
  return m;
}

namespace {

// A crop's render identity ("<scene>-<field>", prepared_scene.h) against the manifest's: a
// crop of an earlier farm, of a scene edited between tasks, or of a field file that changed.
void check_identity(const std::string& file, const std::string& identity, const FarmManifest& m,
                    std::size_t k) {
  if (identity == m.render_identity) return;
  const std::string fix = fmt::format("run task.sh {} again, then assemble", k);
  if (identity.empty())
    throw InputError(file, "tensorloom:renderIdentity",
                     "this crop does not say which render it belongs to (an older tensorloom, or "
                     "not a crop of this farm)",
                     fix);
  const std::size_t dash = m.render_identity.find('-');
  const bool same_scene = identity.compare(0, dash, m.render_identity, 0, dash) == 0;
  throw InputError(file, "tensorloom:renderIdentity",
                   same_scene ? "rendered from another field than the farm's (the field file "
                                "changed since tensorloom farm)"
                              : "rendered from another scene than the farm's (the scene file or "
                                "the farm's settings changed since tensorloom farm)",
                   fix + " (or write the farm again and render all its tasks)");
}

// Every crop's EXR, checked against the manifest and against crop 0 before anything is
// written; the header of crop 0.
ExrHeader check_crops(const std::string& dir, const FarmManifest& m,
                      std::vector<std::string>& files) {
  std::unique_ptr<ExrHeader> first;
  int next_row = 0;
  for (std::size_t k = 0; k < m.crops.size(); ++k) {
    files.push_back(farm_crop_file(dir, k, ".exr"));
    if (!fs::is_regular_file(files.back()))
      throw InputError(files.back(), "", "this crop has not been rendered (or failed)",
                       fmt::format("run task.sh {} again, then assemble", k));
    const ExrHeader h = ExrReader(files.back()).header();
    const PixelRect& c = m.crops[k];
    if (h.width != m.width || h.height != m.height || !(h.window == c) || c.y0 != next_row)
      throw InputError(files.back(), "dataWindow",
                       fmt::format("holds [{},{},{},{}] of a {}x{} image, not crop {} of the "
                                   "manifest [{},{},{},{}] of {}x{}",
                                   h.window.x0, h.window.y0, h.window.x1, h.window.y1, h.width,
                                   h.height, k, c.x0, c.y0, c.x1, c.y1, m.width, m.height),
                       "render this crop again with task.sh");
    next_row = c.y1;
    check_identity(files.back(), h.render_identity, m, k);
    if (!first) {
      first = std::make_unique<ExrHeader>(h);
    } else if (h.seed != first->seed || h.samples_per_pixel != first->samples_per_pixel ||
               h.lambda_ref != first->lambda_ref || h.world_to_ndc != first->world_to_ndc ||
               h.plane_frame != first->plane_frame || h.data_channels != first->data_channels ||
               h.extra_channels != first->extra_channels ||
               h.scalar_channels != first->scalar_channels || h.compression != first->compression) {
      throw InputError(files.back(), "header",
                       "rendered with other settings than crop 0 (seed, samples, field scale, "
                       "camera, plane, channels or compression)",
                       "render every crop from the same farm folder");
    }
  }
  if (next_row != m.height)
    throw InputError(dir, "crops", "the crops do not cover the image",
                     "write the farm again with tensorloom farm");
  return *first;
}

// The render identity a preview wrote (preview_writer.h): PNG's text, TIFF's description.
std::string preview_identity(const ImageFileReader& in) {
  const std::string text = in.string_attribute("tensorloom:renderIdentity");
  if (!text.empty()) return text;
  const std::string description = in.string_attribute("ImageDescription");
  const std::string key = "tensorloom:renderIdentity=";
  if (description.rfind(key, 0) != 0) return std::string();
  return description.substr(key.size(), description.find('\n') - key.size());  // then provenance
}

// The rows of every preview crop of `kind`, copied as encoded (bands of rows too).
// Preview crop k of `ext`, opened and checked (its size, its render identity).
std::unique_ptr<ImageFileReader> open_preview_crop(const std::string& dir, const FarmManifest& m,
                                                   const std::string& ext, std::size_t k) {
  const std::string file = farm_crop_file(dir, k, ext);
  std::string error;
  std::unique_ptr<ImageFileReader> in = image_plugin().open_reader(file, error);
  const PixelRect& c = m.crops[k];
  if (!in || in->spec().width != m.width || in->spec().height != c.height() ||
      in->spec().channels != 4)
    throw InputError(file, "", "this preview crop is missing or not of its crop's size",
                     fmt::format("run task.sh {} again, then assemble", k));
  check_identity(file, preview_identity(*in), m, k);
  return in;
}

// Every preview crop the outputs need, checked before any output is opened.
void check_preview_crops(const std::string& dir, const FarmManifest& m,
                         const std::vector<std::string>& outputs) {
  const std::vector<std::string> rendered = farm_preview_extensions(m.outputs);
  for (const std::string& o : outputs) {
    const OutputKind kind = assembly_kind(o);
    if (kind == OutputKind::kExr) continue;
    const std::string ext = output_format(kind).extension;
    if (std::find(rendered.begin(), rendered.end(), ext) == rendered.end())
      throw InputError("", "-o " + o, "the tasks rendered no " + ext + " crops",
                       "name " + ext + " among the farm's outputs (tensorloom farm -o)");
    for (std::size_t k = 0; k < m.crops.size(); ++k) open_preview_crop(dir, m, ext, k);
  }
}

// The rows of every preview crop of `kind`, copied as encoded (bands of rows too).
void copy_preview_crops(const std::string& dir, const FarmManifest& m, OutputKind kind,
                        PreviewWriter& out) {
  const std::string ext = output_format(kind).extension;
  std::vector<uint16_t> rows;
  for (std::size_t k = 0; k < m.crops.size(); ++k) {
    const std::string file = farm_crop_file(dir, k, ext);
    const std::unique_ptr<ImageFileReader> in = open_preview_crop(dir, m, ext, k);
    const PixelRect& c = m.crops[k];
    const bool sixteen_bit = kind != OutputKind::kPng;
    for (int y = c.y0; y < c.y1; y += m.band_rows) {
      const int y1 = std::min(c.y1, y + m.band_rows);
      rows.resize(static_cast<std::size_t>(m.width) * 4 * static_cast<std::size_t>(y1 - y));
      if (const std::string error = in->read_rows(y - c.y0, y1 - c.y0, sixteen_bit, rows.data());
          !error.empty())
        throw InputError(file, "", "cannot read the preview crop: " + error,
                         fmt::format("run task.sh {} again, then assemble", k));
      out.write_encoded(y, y1, rows.data());
    }
  }
}

}  // namespace

AssemblyReport assemble_farm(const std::string& dir, const FarmManifest& m,
                             const std::vector<std::string>& outputs, const std::string& software) {
  AssemblyReport report;
  DeferredCommits commits;  // the outputs take their names together, or none does
  std::vector<std::string> files;
  ExrHeader final_header = check_crops(dir, m, files);
  check_preview_crops(dir, m, outputs);
  final_header.window = {0, 0, m.width, m.height};
  final_header.scene_hash = m.scene_hash;
  final_header.tile_size = m.band_rows;
  final_header.software = software;
  final_header.provenance = without_crop(final_header.provenance);
  std::vector<std::unique_ptr<ExrWriter>> exrs;
  std::vector<std::unique_ptr<PreviewWriter>> previews;
  std::vector<OutputKind> preview_kinds;
  for (const std::string& o : outputs) {
    const std::string path = resolved(dir, o);
    const OutputKind kind = assembly_kind(o);
    if (kind == OutputKind::kExr) {
      exrs.push_back(std::make_unique<ExrWriter>(path, final_header));
    } else {
      previews.push_back(
          std::make_unique<PreviewWriter>(path, final_header.window, software, final_header.dpi,
                                          final_header.render_identity, final_header.provenance));
      preview_kinds.push_back(kind);
    }
  }
  FilmBand band;
  for (std::size_t k = 0; k < m.crops.size(); ++k) {
    ExrReader crop(files[k]);
    const PixelRect& c = m.crops[k];
    for (int y = c.y0; y < c.y1; y += m.band_rows) {
      band.rect = {0, y, m.width, std::min(c.y1, y + m.band_rows)};
      crop.read_band(band);
      for (auto& w : exrs) w->write_band(band);
      ++report.bands;
      report.band_bytes = std::max(report.band_bytes, band.pixels.size() * sizeof(FilmPixel));
    }
  }
  for (std::size_t p = 0; p < previews.size(); ++p)
    copy_preview_crops(dir, m, preview_kinds[p], *previews[p]);
  for (auto& w : exrs) w->commit();
  for (auto& w : previews) w->commit();
  commits.commit();
  return report;
}

}  // namespace tl
