// The kernel's one exception type: a code a program can branch on and a
// message a person can act on. Every kernel function that can fail throws it.
#pragma once

#include <stdexcept>
#include <string>
#include <utility>

namespace versor {

enum class ErrorCode {
  InvalidArgument,  // a caller passed a value the operation cannot take
  Geometry,         // a valid request whose geometry is broken (open mesh, ...)
  Io,               // a file could not be read or written
  Format,           // a file's content is malformed (the message names file and line/byte)
  Limit,            // a configured limit was reached
};

class Error : public std::runtime_error {
 public:
  Error(ErrorCode code, const std::string& message, std::string site = {})
      : std::runtime_error(message), code_(code), site_(std::move(site)) {}
  ErrorCode code() const noexcept { return code_; }
  // Where the shape whose evaluation failed was made ("file.lua:7"), when
  // the failure came later than that (at export, in a query); else "".
  const std::string& site() const noexcept { return site_; }

 private:
  ErrorCode code_;
  std::string site_;
};

[[noreturn]] inline void fail(ErrorCode code, const std::string& message) {
  throw Error(code, message);
}

// The one way a front end words an error for people, said from `where`:
// a file ("gear.lua"), a line ("gear.lua:11") or nothing. The file is
// named once:
//   no site:                  "gear.lua:11: message"
//   site, `where` its file:   "gear.lua:9: message"
//   site in `where`'s file:   "gear.lua:11: message (in the shape made at line 9)"
//   site elsewhere:           "gear.lua:11: message (in the shape made at lib.lua:9)"
// A file name Lua shortened ("...tail/gear.lua") is the same file as its
// full name.
std::string located(const Error& e, const std::string& where);

}  // namespace versor
