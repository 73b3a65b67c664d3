// farm.h — one render split into crops for a cluster, and the crops assembled again.
//
//   tensorloom farm SCENE --tasks 16 --out poster.farm   plans the crops, warms the stage cache
//                                                        and writes the scripts below
//   sbatch-less:  poster.farm/run-local.sh               every task here, then the assembly
//   on Slurm:     poster.farm/submit.sh                  a job array (one task per crop) and a
//                                                        job that assembles once all succeeded
//                                                        (--dependency=afterok)
//
// The crops are strips of whole rows, each a multiple of the EXR tile height (the bands of
// renderer.h), so every crop is rendered with the pixels, packets and bands of the full image
// and assembly only copies rows: the assembled EXR equals the single-process render's bit for
// bit (same header, same pixels, same tiles). Previews are assembled from preview crops the
// tasks write beside their EXRs (encoded from full-precision colour, as a single render's are),
// so they are byte-identical too. The assembly streams one band of rows at a time
// from the crop that holds it into the final tiled EXR and any previews, so its memory is a
// band (width × 64 rows × 64 bytes) however large the poster.
//
// The manifest (farm.json) is plain data: the scene file, the overrides, the image size, the
// crops, the scene's hash without the crop, the outputs; tasks and the assembly read it.
#pragma once

#include <string>
#include <vector>

#include "render/film.h"

namespace tl {

struct FarmManifest {
  std::string scene;                   // absolute path of the scene file
  std::vector<std::string> overrides;  // --set key=value, as given (no crop)
  std::string tensorloom;              // the executable the scripts run (absolute)
  std::string cache_dir;               // shared by the tasks (absolute)
  int width = 0, height = 0, band_rows = 64, threads = 0;
  std::string scene_hash;            // of the scene without a crop (the single render's)
  std::string render_identity;       // every crop's (prepared_scene.h): scene and field
  std::vector<PixelRect> crops;      // in order of y
  std::vector<std::string> outputs;  // what the assembly writes (.exr, .png, .tif)
};

// `tasks` strips of whole bands, as even as whole bands allow (fewer when the image has fewer
// bands), top to bottom, covering the image.
std::vector<PixelRect> farm_crops(int width, int height, int tasks, int band_rows);

// Writes farm.json, task.sh, run-local.sh, farm.sbatch, assemble.sbatch and submit.sh in
// `dir` (created), and the folders crops/ and logs/; the crops of an earlier farm in that
// folder are removed (they belong to another render). Returns how many files it removed.
int write_farm(const std::string& dir, const FarmManifest& manifest);

// Throws InputError naming the file for a missing or malformed manifest.
FarmManifest read_farm_manifest(const std::string& dir);

// The crop file of task k ("crops/crop-0003.exr" for extension ".exr").
std::string farm_crop_file(const std::string& dir, std::size_t k, const std::string& extension);
// The preview kinds among `outputs` (".png", ".tif"), each once: the tasks render them too.
std::vector<std::string> farm_preview_extensions(const std::vector<std::string>& outputs);
// What a farm's assembly will write of `outputs` (the figure pages left out: they come from the
// scene); throws InputError for a kind an assembly cannot write, for nothing left, and for
// previews of a scene with annotations (an assembled preview has none).
std::vector<std::string> assembly_outputs(const std::vector<std::string>& outputs,
                                          const std::string& scene_path, bool annotations);

struct AssemblyReport {
  int bands = 0;
  std::size_t band_bytes = 0;  // the largest band held at once
};

// Streams the crops of `dir` into `outputs` (.exr and previews; relative names are inside
// `dir`). Throws InputError naming a crop that is missing, from another scene or another size,
// or not where the manifest says.
AssemblyReport assemble_farm(const std::string& dir, const FarmManifest& manifest,
                             const std::vector<std::string>& outputs, const std::string& software);

}  // namespace tl
