#include "app/field_options.h"

#include "core/error.h"

namespace tl {

void check_field_source_options(const CLI::App& app, const std::string& file) {
  static const char* const kBuiltin[] = {
      "--load",      "--plane",   "--plane-origin",    "--plane-u", "--plane-v",  "--resolution",
      "--magnitude", "--poisson", "--half-separation", "--load-at", "--min-depth"};
  static const char* const kRead[] = {"--array", "--components", "--cut", "--time"};
  for (const char* option : kBuiltin)
    if (!file.empty() && app.count(option) > 0)
      throw InputError(file, option, "a built-in field's option, given with a field file",
                       "drop it, or drop the file to make the built-in field");
  for (const char* option : kRead)
    if (file.empty() && app.count(option) > 0)
      throw InputError("", option, "reads a field file, and none was given",
                       "give the file, or drop the option for the built-in field");
}

void add_field_options(CLI::App& app, BuiltinField& o) {
  app.add_option("--load", o.load,
                 "Built-in load case (cantilever: the beam of src/sources/cantilever.h, 10:1)")
      ->check(CLI::IsMember({"one-point", "two-point", "cantilever"}))
      ->capture_default_str();
  app.add_option("--plane", o.plane, "Axis-aligned cut through the cube [-1,1]^3: x=c, y=c or z=c")
      ->capture_default_str();
  app.add_option("--plane-origin", o.plane_origin, "General cut: a corner of the rectangle (x,y,z)")
      ->delimiter(',')
      ->expected(3);
  app.add_option("--plane-u", o.plane_u, "General cut: first edge vector (x,y,z)")
      ->delimiter(',')
      ->expected(3);
  app.add_option("--plane-v", o.plane_v, "General cut: second edge vector, orthogonal to u")
      ->delimiter(',')
      ->expected(3);
  app.add_option("--resolution", o.resolution, "Grid vertices per side: N or NxM")
      ->capture_default_str();
  app.add_option("--magnitude", o.magnitude, "Load magnitude P (positive pushes into the cube)")
      ->capture_default_str();
  app.add_option("--poisson", o.poisson, "Poisson's ratio nu, in (-1, 0.5)")->capture_default_str();
  app.add_option("--half-separation", o.half_separation,
                 "Two-point load: loads at (-d,0) and (+d,0)")
      ->capture_default_str();
  app.add_option("--load-at", o.load_at,
                 "Custom load x,y,P on the top face (repeatable; replaces --load)");
  app.add_option("--min-depth", o.min_depth,
                 "Points closer to the top face are evaluated at this depth")
      ->capture_default_str();
}

void add_field_scale_options(CLI::App& app, FieldScaleParams& scale) {
  app.add_option_function<double>(
         "--lambda-ref", [&scale](double v) { scale.lambda_ref = v; },
         "The field's stress level, in its units (default: automatic, the 95th percentile of "
         "|lambda|, as a scene's field.lambda_ref)")
      ->check(CLI::PositiveNumber);
  app.add_option_function<double>(
         "--relative-shear-constant", [&scale](double v) { scale.relative_shear_constant = v; },
         "A of Eq. 1, in the field's units (default: automatic, 0.05 lambda_ref)")
      ->check(CLI::PositiveNumber);
}

void add_read_options(CLI::App& app, ReadOptions& read) {
  app.add_option("--array", read.tensor_array,
                 "Name of the tensor array (default: the active tensors, else the one named "
                 "like stress)");
  app.add_option("--components", read.components,
                 "Order of the tensor's components, e.g. xx,yy,zz,xy (default: by count), or "
                 "one array per component, e.g. xx=S11,yy=S22,xy=S12");
  app.add_option_function<std::string>(
      "--cut", [r = &read](const std::string& text) { r->cut = parse_solid_cut(text, "--cut"); },
      "Cut a 3-D solid by a plane: origin=x,y,z,normal=a,b,c (and up=u,v,w, the 2-D y axis)");
  app.add_option("--time", read.time,
                 "A collection's time step (.pvd, XDMF, Exodus): a value, first or last "
                 "(default: last)");
}

}  // namespace tl
