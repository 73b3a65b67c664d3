// build_info.cpp — this build as every render records it (pipeline/provenance.h): the version,
// the source revision CMake read (src/CMakeLists.txt: again after each commit or checkout) and
// the instruction set it was compiled for. Alone in its file, so a new revision recompiles
// this file only.
#include "pipeline/build_info.h"

namespace tl {

BuildInfo this_build() {
  return {TENSORLOOM_VERSION, TENSORLOOM_REVISION, TENSORLOOM_ISA_NAME};
}

}  // namespace tl
