#include "core/check.h"

#include <filesystem>

namespace tl {
namespace {

std::string describe(const char* condition, const char* invariant, const char* file, int line,
                     const std::string& seen) {
  std::string out = "invariant broken: " + std::string(invariant) + " (" + condition + " at " +
                    std::filesystem::path(file).filename().string() + ":" + std::to_string(line) +
                    ")";
  if (!seen.empty()) out += "; " + seen;
  return out;
}

}  // namespace

InternalError::InternalError(const char* condition, const char* invariant, const char* file,
                             int line, const std::string& seen)
    : std::logic_error(describe(condition, invariant, file, line, seen)) {}

}  // namespace tl
