#include "sources/vtu_writer.h"

#include "field/eigen2.h"
#include "field/invariants.h"
#include "sources/vtu_builder.h"

namespace tl {

void write_vtu(const TensorField2& field, const std::string& path, const VtuWriteOptions& options) {
  const std::size_t n = field.mesh.points.size();
  VtuBuilder b;
  b.points.resize(3 * n);
  std::vector<double> tensor(9 * n), tensor2d(3 * n), eig(2 * n), major(3 * n), tau(n), taur(n);
  // A 2-D vector (or, `point`, a position) in the axes the points are written in.
  const PlaneFrame& f = field.frame;
  const auto to_points_axes = [&](double x, double y, bool point = false) {
    if (!options.world_points) return Vec3{x, y, 0};
    return (point ? f.origin : Vec3{0, 0, 0}) + x * f.e1 + y * f.e2;
  };
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 p = field.mesh.points[i];
    const SymTensor2& t = field.tensors[i];
    const Eigen2 e = eigen_decompose(t);
    const Invariants inv = compute_invariants(e, options.relative_shear_constant);
    const Vec3 at = to_points_axes(p.x, p.y, true), m = to_points_axes(e.major.x, e.major.y);
    const Vec3 row_x = to_points_axes(t.xx, t.xy), row_y = to_points_axes(t.xy, t.yy);
    // E·T·Eᵀ = Σ E_a T_ab E_bᵀ, with E's columns the points' images of the 2-D axes.
    const Vec3 ex = to_points_axes(1, 0), ey = to_points_axes(0, 1);
    const Vec3 col[3] = {row_x.x * ex + row_y.x * ey, row_x.y * ex + row_y.y * ey,
                         row_x.z * ex + row_y.z * ey};
    b.points[3 * i] = at.x, b.points[3 * i + 1] = at.y, b.points[3 * i + 2] = at.z;
    const double m9[9] = {col[0].x, col[1].x, col[2].x, col[0].y, col[1].y,
                          col[2].y, col[0].z, col[1].z, col[2].z};
    std::copy(m9, m9 + 9, tensor.begin() + 9 * static_cast<std::ptrdiff_t>(i));
    tensor2d[3 * i] = t.xx, tensor2d[3 * i + 1] = t.yy, tensor2d[3 * i + 2] = t.xy;
    eig[2 * i] = e.lambda1, eig[2 * i + 1] = e.lambda2;
    major[3 * i] = m.x, major[3 * i + 1] = m.y, major[3 * i + 2] = m.z;
    tau[i] = inv.tau, taur[i] = inv.tau_r;
  }
  for (const auto& t : field.mesh.triangles) b.add_cell(VtuBuilder::kTriangle, {t[0], t[1], t[2]});
  b.point_array("tensor", 9, std::move(tensor));
  b.point_array("tensor2d", 3, std::move(tensor2d));
  b.point_array("eigenvalues", 2, std::move(eig));
  b.point_array("major", 3, std::move(major));
  b.point_array("tau", 1, std::move(tau));
  b.point_array("tauR", 1, std::move(taur));
  b.active_tensors = "tensor";
  b.active_scalars = "tauR";
  bool frame_in_metadata = false;
  for (const FieldMetadata& md : field.metadata) {
    frame_in_metadata |= md.name == "tensorloom.plane_frame";
    b.field_array(md.name, md.components, md.values);
  }
  if (!frame_in_metadata) {
    b.field_array(
        "tensorloom.plane_frame", 3,
        {f.origin.x, f.origin.y, f.origin.z, f.e1.x, f.e1.y, f.e1.z, f.e2.x, f.e2.y, f.e2.z});
  }
  b.write(path, "written by tensorloom from " + field.origin);
}

}  // namespace tl
