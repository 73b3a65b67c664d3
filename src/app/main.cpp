// tensorloom — the command line. One executable, one subcommand per task:
//   tensorloom field  …   make a built-in stress field and write it as .vtu
//   tensorloom info FILE  print what a field file holds
//   tensorloom segment …  topology and cells of a field (cached), with report and pictures
//   tensorloom render SCENE.json  ray-trace a scene to EXR and PNG (and PDF/SVG figures)
//   tensorloom farm SCENE.json …  split a render into crop tasks (Slurm or local)
//   tensorloom assemble DIR       the crops into the final image
//   tensorloom cache list|size|clear   the stage cache folder
//   tensorloom compare A.exr B.exr     two renders channel by channel (0 same, 1 different)
//   tensorloom test SUITE              a suite of renders against references, an HTML report
// Errors a user can fix are printed as one line on stderr with exit status 2 (the command
// line's own errors too); out of memory 3, internal errors 4, an interrupt 128 + the signal
// (130 for SIGINT, 143 for SIGTERM) — docs/command-line.md, "Exit status".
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
  tl::install_interrupt_handlers();  // first: before any thread exists
  tl::register_field_command(app);
  tl::register_info_command(app);
  tl::register_segment_command(app);
  tl::register_render_command(app);
  tl::register_farm_commands(app);
  tl::register_cache_command(app);
  tl::register_compare_command(app);
  tl::register_test_command(app);
  try {
    app.parse(argc, argv);
  } catch (const tl::CommandExit& e) {
    return e.status;
  } catch (const CLI::ParseError& e) {
    const int status = app.exit(e);  // prints the message (or the help, the version)
    return status == 0 ? 0 : 2;
  } catch (const tl::InputError& e) {
    std::cerr << "tensorloom: error: " << e.what() << "\n";
    return 2;
  } catch (const tl::Interrupted&) {
    std::cerr << "tensorloom: interrupted; no output was written (earlier files are unchanged)\n";
    return tl::interrupt_exit_status();
  } catch (const std::bad_alloc&) {
    std::cerr << "tensorloom: error: out of memory\n";
    return 3;
  } catch (const std::exception& e) {
    std::cerr << "tensorloom: internal error: " << e.what() << "\n";
    return 4;
  }
  return 0;
}
