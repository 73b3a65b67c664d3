#include "sources/exodus_reader.h"

#include <exodusII.h>
#include <netcdf.h>

#include <algorithm>
#include <cctype>
#include <vector>

#include "core/error.h"
#include "sources/time_steps.h"
#include "sources/vtk_cells.h"

namespace tl {
namespace {

constexpr int kExodusOk = 0;  // EX_NOERR, which exodusII.h 6.02 does not define; EX_WARN is 1

// Closes the Exodus file on scope exit.
struct ExodusFile {
  int id = -1;
  ~ExodusFile() {
    if (id >= 0) ex_close(id);
  }
};

std::string upper(std::string s) {
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

// An Exodus element type as a VTK type: 0 skipped (bars), -2 unknown. Solids are kept for a
// cut (solid_cut.h), by their corners: Exodus numbers them first, in VTK's order.
int vtk_type_of(const std::string& exodus_type, int nodes) {
  const std::string t = upper(exodus_type);
  const auto starts = [&](const char* p) { return t.rfind(p, 0) == 0; };
  if (starts("TRI")) return nodes == 3 ? 5 : nodes == 6 ? 22 : -2;
  if (starts("QUAD") || starts("SHELL"))
    return nodes == 4 ? 9 : nodes == 8 ? 23 : nodes == 9 ? 28 : -2;
  if (starts("BAR") || starts("BEAM") || starts("TRUSS") || starts("SPHERE") || starts("EDGE"))
    return 0;
  if (starts("TET")) return nodes == 4 ? 10 : nodes == 10 ? 24 : -2;
  if (starts("HEX")) return nodes == 8 ? 12 : nodes == 20 ? 25 : nodes == 27 ? 29 : -2;
  if (starts("WEDGE")) return nodes == 6 ? 13 : nodes == 15 ? 26 : -2;
  if (starts("PYRAMID")) return nodes == 5 ? 14 : nodes == 13 ? 27 : -2;
  return -2;
}

std::vector<std::string> variable_names(int exo, const char* kind, const std::string& file) {
  int count = 0;
  if (ex_get_var_param(exo, kind, &count) < 0 || count < 0)
    throw InputError(file, "variables", "cannot read the variable count", "");
  std::vector<std::vector<char>> storage(static_cast<std::size_t>(count),
                                         std::vector<char>(MAX_STR_LENGTH + 1, '\0'));
  std::vector<char*> names;
  for (auto& s : storage) names.push_back(s.data());
  if (count > 0 && ex_get_var_names(exo, kind, count, names.data()) < 0)
    throw InputError(file, "variables", "cannot read the variable names", "");
  std::vector<std::string> out;
  for (auto& s : storage) out.emplace_back(s.data());
  return out;
}

struct Block {
  int id = 0;
  int cells = 0;
};

// Reads the element blocks' cells into `ds`; returns the blocks (for element variables).
std::vector<Block> read_blocks(int exo, int n_blocks, const std::string& file, VtkDataset& ds) {
  std::vector<int> ids(static_cast<std::size_t>(n_blocks));
  if (n_blocks > 0 && ex_get_elem_blk_ids(exo, ids.data()) < 0)
    throw InputError(file, "element blocks", "cannot read the block ids", "");
  std::vector<Block> blocks;
  for (const int id : ids) {
    char type[MAX_STR_LENGTH + 1] = {};
    int cells = 0, per = 0, attributes = 0;
    const std::string where = "element block " + std::to_string(id);
    if (ex_get_elem_block(exo, id, type, &cells, &per, &attributes) < 0 || cells < 0 || per < 0 ||
        cells > 1 << 27 || per > 64)
      throw InputError(file, where, "cannot read the block", "");
    const int vtk = vtk_type_of(type, per);
    if (vtk == -2)
      throw InputError(file, where,
                       std::string("element type ") + type + " with " + std::to_string(per) +
                           " nodes is not read",
                       "write TRI3, TRI6, QUAD4, QUAD8, QUAD9, TETRA4, TETRA10, HEX8, HEX20, "
                       "HEX27, WEDGE6, WEDGE15, PYRAMID5 or PYRAMID13");
    std::vector<int> conn(static_cast<std::size_t>(cells) * static_cast<std::size_t>(per));
    if (!conn.empty() && ex_get_elem_conn(exo, id, conn.data()) != kExodusOk)
      throw InputError(file, where, "cannot read the connectivity", "");
    std::vector<uint32_t> nodes;
    for (int c = 0; c < cells; ++c) {
      nodes.clear();
      for (int k = 0; k < per; ++k) {
        const int n = conn[static_cast<std::size_t>(c * per + k)] - 1;  // Exodus counts from 1
        if (n < 0 || static_cast<std::size_t>(n) >= ds.points.size())
          throw InputError(file, where + ", element " + std::to_string(c + 1),
                           "node " + std::to_string(n + 1) + " out of range",
                           "the file is corrupt");
        nodes.push_back(static_cast<uint32_t>(n));
      }
      if (vtk == 0)
        ++ds.skipped_cells;
      else
        add_vtk_cell(vtk, nodes, ds.cells, file, where + ", element " + std::to_string(c + 1), ds);
      ++ds.cells;
    }
    blocks.push_back({id, cells});
  }
  return blocks;
}

// One variable's values at `step` (1-based) through NetCDF, for the files Exodus 6.02 cannot
// find them in: a file whose header lacks the "file_size" attribute (meshio writes none) is
// taken for the old layout (one vals_nod_var for all variables), yet holds one netCDF variable
// per Exodus variable (vals_nod_var1, vals_elem_var1eb1, …), as every writer since 2006 does.
bool read_by_netcdf(int exo, const std::string& name, int step, std::vector<double>& values) {
  int var = 0, rank = 0;
  if (nc_inq_varid(exo, name.c_str(), &var) != NC_NOERR ||
      nc_inq_varndims(exo, var, &rank) != NC_NOERR || rank != 2)
    return false;
  int dims[2];
  std::size_t steps = 0, length = 0;
  nc_inq_vardimid(exo, var, dims);
  nc_inq_dimlen(exo, dims[0], &steps);
  nc_inq_dimlen(exo, dims[1], &length);
  if (static_cast<std::size_t>(step) > steps || length != values.size()) return false;
  const std::size_t start[2] = {static_cast<std::size_t>(step - 1), 0}, count[2] = {1, length};
  return nc_get_vara_double(exo, var, start, count, values.data()) == NC_NOERR;
}

// The nodal and element variables at `step` (1-based) as point and cell arrays. Exodus
// returns a warning (> 0), not an error, for a variable it cannot find: both are failures here.
void read_variables(int exo, int step, const std::vector<Block>& blocks, const std::string& file,
                    VtkDataset& ds) {
  const auto nodal = variable_names(exo, "n", file);
  for (std::size_t v = 0; v < nodal.size(); ++v) {
    VtkArray a{nodal[v], 1, std::vector<double>(ds.points.size())};
    const int index = static_cast<int>(v + 1);
    if (ex_get_nodal_var(exo, step, index, static_cast<int64_t>(ds.points.size()),
                         a.values.data()) != kExodusOk &&
        !read_by_netcdf(exo, "vals_nod_var" + std::to_string(index), step, a.values))
      throw InputError(file, "nodal variable '" + nodal[v] + "'", "cannot read its values",
                       "the file may be truncated; write it again");
    ds.point_arrays.push_back(std::move(a));
  }
  const auto element = variable_names(exo, "e", file);
  for (std::size_t v = 0; v < element.size(); ++v) {
    VtkArray a{element[v], 1, {}};
    bool everywhere = true;
    const int index = static_cast<int>(v + 1);
    for (std::size_t b = 0; b < blocks.size(); ++b) {
      std::vector<double> values(static_cast<std::size_t>(blocks[b].cells));
      // A variable a block does not define fails to read: then it is not a field of the mesh.
      everywhere &= blocks[b].cells == 0 ||
                    ex_get_elem_var(exo, step, index, blocks[b].id, blocks[b].cells,
                                    values.data()) == kExodusOk ||
                    read_by_netcdf(
                        exo, "vals_elem_var" + std::to_string(index) + "eb" + std::to_string(b + 1),
                        step, values);
      a.values.insert(a.values.end(), values.begin(), values.end());
    }
    if (everywhere) ds.cell_arrays.push_back(std::move(a));
  }
}

}  // namespace

VtkDataset read_exodus(const std::string& file, const std::string& time) {
  // NetCDF first: Exodus prints its own misleading message ("a netcdf library that does not
  // support netcdf-4") for any file NetCDF cannot open, truncated ones included.
  int probe = -1;
  if (nc_open(file.c_str(), NC_NOWRITE, &probe) != NC_NOERR)
    throw InputError(file, "", "not a NetCDF file (classic or netCDF-4), so not Exodus II",
                     "the file is truncated or not an Exodus II file; write it again");
  nc_close(probe);
  ex_opts(0);  // errors are reported here, not printed (and never abort the process)
  int cpu_word = sizeof(double), io_word = 0;
  float version = 0;
  ExodusFile exo;
  exo.id = ex_open(file.c_str(), EX_READ, &cpu_word, &io_word, &version);
  if (exo.id < 0)
    throw InputError(file, "", "not an Exodus II file the Exodus library can open",
                     "give an Exodus II file (.e, .exo), or a VTK or XDMF file");
  char title[MAX_LINE_LENGTH + 1] = {};
  int dims = 0, nodes = 0, elements = 0, n_blocks = 0, node_sets = 0, side_sets = 0;
  if (ex_get_init(exo.id, title, &dims, &nodes, &elements, &n_blocks, &node_sets, &side_sets) !=
          kExodusOk ||
      nodes <= 0 || dims < 2 || dims > 3)
    throw InputError(file, "header", "cannot read the header, or the file has no nodes", "");
  // A planar field of more nodes than this is not a field tensorloom can draw; a corrupt
  // header must not become an out-of-memory kill.
  constexpr int kMaxCount = 1 << 27;
  if (nodes > kMaxCount || elements > kMaxCount || n_blocks > 1 << 16)
    throw InputError(file, "header",
                     std::to_string(nodes) + " nodes, " + std::to_string(elements) + " elements, " +
                         std::to_string(n_blocks) + " blocks: more than tensorloom reads",
                     "the header is corrupt, or cut the mesh down first");
  std::vector<double> x(static_cast<std::size_t>(nodes)), y(x.size()), z(x.size(), 0.0);
  if (ex_get_coord(exo.id, x.data(), y.data(), dims == 3 ? z.data() : nullptr) != kExodusOk)
    throw InputError(file, "coordinates", "cannot read the node coordinates", "");
  VtkDataset ds;
  for (std::size_t i = 0; i < x.size(); ++i) ds.points.push_back({x[i], y[i], z[i]});
  const std::vector<Block> blocks = read_blocks(exo.id, n_blocks, file, ds);
  float fdummy = 0;
  char cdummy[MAX_STR_LENGTH + 1] = {};
  int steps = 0;
  ex_inquire(exo.id, EX_INQ_TIME, &steps, &fdummy, cdummy);
  if (steps <= 0)
    throw InputError(file, "time steps", "the file has no time steps, so no variables",
                     "write the stress as nodal or element variables");
  std::vector<double> times(static_cast<std::size_t>(steps));
  if (ex_get_all_times(exo.id, times.data()) != kExodusOk)
    throw InputError(file, "time steps", "cannot read the times", "");
  const std::size_t chosen = pick_time_step(times, time, file);
  read_variables(exo.id, static_cast<int>(chosen + 1), blocks, file, ds);
  ds.notes.push_back(time_step_note(times, chosen, time));
  ds.notes.push_back("Exodus: " + std::to_string(blocks.size()) + " element blocks, " +
                     std::to_string(ds.point_arrays.size()) + " nodal and " +
                     std::to_string(ds.cell_arrays.size()) + " element variables");
  return ds;
}

}  // namespace tl
