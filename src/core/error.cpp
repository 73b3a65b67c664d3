#include "core/error.h"

namespace tl {
namespace {

// "file:place: what. Fix: fix" with empty parts left out.
std::string compose(const std::string& file, const std::string& place, const std::string& what,
                    const std::string& fix) {
  std::string out;
  if (!file.empty()) out += file;
  if (!place.empty()) out += (out.empty() ? "" : ":") + place;
  if (!out.empty()) out += ": ";
  out += what;
  if (!fix.empty()) out += ". Fix: " + fix;
  return out;
}

}  // namespace

InputError::InputError(std::string file, std::string place, std::string what, std::string fix)
    : std::runtime_error(compose(file, place, what, fix)),
      file_(std::move(file)),
      place_(std::move(place)),
      what_(std::move(what)),
      fix_(std::move(fix)) {}

}  // namespace tl
