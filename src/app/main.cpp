// tensorloom — the command line. One executable, one subcommand per task:
//   tensorloom field  …   make a built-in stress field and write it as .vtu
//   tensorloom info FILE  print what a field file holds
//   tensorloom segment …  topology and cells of a field (cached), with report and pictures
//   tensorloom render SCENE.json  ray-trace a scene to EXR and PNG (and PDF/SVG figures)
//   tensorloom farm SCENE.json …  split a render into crop tasks (Slurm or local)
//   tensorloom assemble DIR       the crops into the final image
// Errors a user can fix are printed as one line on stderr with a non-zero exit (2).
#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>

#include "app/commands.h"
#include "core/error.h"
#include "core/interrupt.h"

int main(int argc, char** argv) {
  CLI::App app{"tensorloom: ray-traced illustrations of segmented 2D tensor fields"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("tensorloom ") + TENSORLOOM_VERSION +
                                        " (instruction set " + TENSORLOOM_ISA_NAME + ")");
  tl::register_field_command(app);
  tl::register_info_command(app);
  tl::register_segment_command(app);
  tl::register_render_command(app);
  tl::register_farm_commands(app);
  tl::install_interrupt_handlers();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const tl::InputError& e) {
    std::cerr << "tensorloom: error: " << e.what() << "\n";
    return 2;
  } catch (const tl::Interrupted&) {
    std::cerr << "tensorloom: interrupted; no output was written (earlier files are unchanged)\n";
    return 130;
  } catch (const std::bad_alloc&) {
    std::cerr << "tensorloom: error: out of memory\n";
    return 3;
  } catch (const std::exception& e) {
    std::cerr << "tensorloom: internal error: " << e.what() << "\n";
    return 4;
  }
  return 0;
}
