// The kernel's one exception type: a code a program can branch on and a
// message a person can act on. Every kernel function that can fail throws it.
#pragma once

#include <stdexcept>
#include <string>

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
  Error(ErrorCode code, const std::string& message) : std::runtime_error(message), code_(code) {}
  ErrorCode code() const noexcept { return code_; }

 private:
  ErrorCode code_;
};

[[noreturn]] inline void fail(ErrorCode code, const std::string& message) {
  throw Error(code, message);
}

}  // namespace versor
