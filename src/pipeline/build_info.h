// build_info.h — which build made a render: what its provenance records (provenance.h).
#pragma once

#include <string>

namespace tl {

struct BuildInfo {
  std::string version = "unknown", revision = "unknown", isa = "unknown";
};

// This build: version, source revision, instruction set (build_info.cpp, compiled into the
// command and the Python module alike).
BuildInfo this_build();

}  // namespace tl
