// fuzz_targets.h — the bodies of the libFuzzer targets, shared with the test that replays
// tests/data/fuzz/ (so every finding stays fixed in the normal suite, built with any compiler).
//
// Each takes arbitrary bytes and must return normally: a parsed result, or an InputError
// caught here. Anything else — a crash, a hang, a leak, a sanitizer report, another exception
// escaping — is a bug. The *_outcome functions say what became of the input ("ok", or
// "error: " and the message), so the replay test can hold every kept input to the outcome it
// must have (tests/data/fuzz/<target>/<input>.expected).
#pragma once

#include <unistd.h>
#include <cstddef>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "cells/cells_io.h"
#include "core/error.h"
#include "phase/stripe_phase_io.h"
#include "scene/scene_file.h"
#include "segmentation/cache.h"
#include "sources/exodus_reader.h"
#include "sources/pvd_reader.h"
#include "sources/pvtu_reader.h"
#include "sources/time_steps.h"
#include "sources/vtk_dataset.h"
#include "sources/vtk_legacy_reader.h"
#include "sources/vtu_reader.h"
#include "sources/xdmf_reader.h"

namespace tl::fuzz {

// VTK bytes → dataset (by `read`) → tensor field.
template <typename Read>
std::string field_outcome(const uint8_t* data, std::size_t size, Read read, const char* name) {
  const std::vector<char> bytes(reinterpret_cast<const char*>(data),
                                reinterpret_cast<const char*>(data) + size);
  try {
    to_tensor_field(read(bytes, name), name, "");
  } catch (const InputError& e) {
    return std::string("error: ") + e.what();
  }
  return "ok";
}

// Legacy VTK.
inline std::string vtk_legacy_outcome(const uint8_t* data, std::size_t size) {
  return field_outcome(data, size, read_vtk_legacy, "fuzz.vtk");
}
inline int vtk_legacy(const uint8_t* data, std::size_t size) {
  vtk_legacy_outcome(data, size);
  return 0;
}

// VTK XML (.vtu: ascii, base64, appended, zlib).
inline std::string vtu_outcome(const uint8_t* data, std::size_t size) {
  return field_outcome(data, size, read_vtu, "fuzz.vtu");
}
inline int vtu(const uint8_t* data, std::size_t size) {
  vtu_outcome(data, size);
  return 0;
}

// Parallel VTK (.pvtu). Every <Piece Source> is answered with one fixed two-cell piece (a quad
// and a triangle, cell and point data), so the fuzzer explores the .pvtu itself, the merging
// of any number of pieces and the welding of their points.
inline std::vector<char> pvtu_fixed_piece(const std::string&) {
  static const std::string piece = R"(<?xml version="1.0"?>
<VTKFile type="UnstructuredGrid" version="1.0" byte_order="LittleEndian">
  <UnstructuredGrid><Piece NumberOfPoints="5" NumberOfCells="2">
    <Points><DataArray type="Float64" NumberOfComponents="3" format="ascii">
      0 0 0  2 0 0  2 1 0  0 1 0  3 0 0</DataArray></Points>
    <Cells>
      <DataArray type="Int64" Name="connectivity" format="ascii">0 1 2 3  1 4 2</DataArray>
      <DataArray type="Int64" Name="offsets" format="ascii">4 7</DataArray>
      <DataArray type="UInt8" Name="types" format="ascii">9 5</DataArray>
    </Cells>
    <PointData Tensors="stress"><DataArray type="Float64" Name="stress" NumberOfComponents="3"
      format="ascii">1 2 0.5  1 2 0.5  1 2 0.5  1 2 0.5  2 1 0</DataArray></PointData>
    <CellData><DataArray type="Float64" Name="cell_stress" NumberOfComponents="3"
      format="ascii">1 2 0.5  4 5 -1</DataArray></CellData>
  </Piece></UnstructuredGrid>
</VTKFile>
)";
  return {piece.begin(), piece.end()};
}
inline std::string pvtu_outcome(const uint8_t* data, std::size_t size) {
  return field_outcome(
      data, size,
      [](const std::vector<char>& bytes, const char* name) {
        return read_pvtu(bytes, name, pvtu_fixed_piece);
      },
      "fuzz.pvtu");
}
inline int pvtu(const uint8_t* data, std::size_t size) {
  pvtu_outcome(data, size);
  return 0;
}

// Scene JSON → SceneDesc, with material presets from the source tree. A first line holding
// '=' is a --set override ("key.path=value") applied before validation.
inline std::string scene_outcome(const uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::string body = text;
  std::vector<std::string> overrides;
  const std::size_t nl = text.find('\n');
  if (nl != std::string::npos && text.substr(0, nl).find('=') != std::string::npos) {
    overrides.push_back(text.substr(0, nl));
    body = text.substr(nl + 1);
  }
  const nlohmann::json j = nlohmann::json::parse(body, nullptr, false);
  if (j.is_discarded()) return "not JSON";
  try {
    read_scene(j, "/nonexistent/fuzz.json", overrides);
  } catch (const InputError& e) {
    return std::string("error: ") + e.what();
  }
  return "ok";
}
inline int scene(const uint8_t* data, std::size_t size) {
  scene_outcome(data, size);
  return 0;
}

// The cache decoders after the checksum — the first byte modulo 3 picks segmentation, cell
// geometry or stripe phase — so the fuzzer reaches the decoding itself.
inline std::string cache_outcome(const uint8_t* data, std::size_t size) {
  if (size == 0) return "empty";
  const std::string payload(reinterpret_cast<const char*>(data) + 1, size - 1);
  std::string why;
  const int which = data[0] % 3;
  const bool ok = which == 0   ? decode_segmentation(payload, why).has_value()
                  : which == 1 ? decode_cell_geometry(payload, why).has_value()
                               : decode_stripe_phase(payload, why).has_value();
  return ok ? "ok" : "error: " + why;
}
inline int cache(const uint8_t* data, std::size_t size) {
  cache_outcome(data, size);
  return 0;
}

// VTK XML PolyData (.vtp: polygons, strips, verts, lines) — read_vtu's other grid type.
inline std::string vtp_outcome(const uint8_t* data, std::size_t size) {
  return field_outcome(data, size, read_vtu, "fuzz.vtp");
}
inline int vtp(const uint8_t* data, std::size_t size) {
  vtp_outcome(data, size);
  return 0;
}

// XDMF with inline XML data (a Format="HDF" item names a file that does not exist: an error).
inline std::string xdmf_outcome(const uint8_t* data, std::size_t size) {
  return field_outcome(
      data, size,
      [](const std::vector<char>& bytes, const std::string& name) {
        return read_xdmf(bytes, name, "");
      },
      "fuzz.xdmf");
}
inline int xdmf(const uint8_t* data, std::size_t size) {
  xdmf_outcome(data, size);
  return 0;
}

// A .pvd collection: its steps parsed and one chosen (the datasets it names are not opened).
inline std::string pvd_outcome(const uint8_t* data, std::size_t size) {
  const std::vector<char> bytes(reinterpret_cast<const char*>(data),
                                reinterpret_cast<const char*>(data) + size);
  try {
    const std::vector<CollectionStep> steps = read_pvd(bytes, "fuzz.pvd");
    std::vector<double> times;
    for (const CollectionStep& step : steps) times.push_back(step.time);
    pick_time_step(times, "", "fuzz.pvd");
  } catch (const InputError& e) {
    return std::string("error: ") + e.what();
  }
  return "ok";
}
inline int pvd(const uint8_t* data, std::size_t size) {
  pvd_outcome(data, size);
  return 0;
}

// Exodus II: the bytes as a file (the Exodus library opens a path), read through NetCDF.
inline std::string exodus_outcome(const uint8_t* data, std::size_t size) {
  const std::filesystem::path path = std::filesystem::temp_directory_path() /
                                     ("tensorloom-fuzz-" + std::to_string(::getpid()) + ".exo");
  {
    std::ofstream out(path, std::ios::binary);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  std::string outcome = "ok";
  try {
    to_tensor_field(read_exodus(path.string(), ""), "fuzz.exo", "");
  } catch (const InputError& e) {
    outcome = std::string("error: ") + e.what();
  }
  std::filesystem::remove(path);
  return outcome;
}
inline int exodus(const uint8_t* data, std::size_t size) {
  exodus_outcome(data, size);
  return 0;
}

}  // namespace tl::fuzz
