// error.h — the one error type of tensorloom.
//
// Every failure a user can cause (a malformed file, a bad parameter, an impossible request)
// is reported as an `InputError` that carries
//   file   the file concerned ("" for command-line parameters),
//   place  where in it: "line 12", "byte 4096", "DataArray 'offsets'", a JSON key path,
//   what   what was wrong: what was expected and what was found,
//   fix    what the user can do about it (may be empty when the message says it all).
// The CLI prints `what()` and exits non-zero; tests assert on the parts.
#pragma once

#include <stdexcept>
#include <string>

namespace tl {

class InputError : public std::runtime_error {
 public:
  InputError(std::string file, std::string place, std::string what, std::string fix = {});

  const std::string& file() const { return file_; }
  const std::string& place() const { return place_; }
  const std::string& message() const { return what_; }
  const std::string& fix() const { return fix_; }

 private:
  std::string file_, place_, what_, fix_;
};

}  // namespace tl
