// The module's own exception types, raised from C++ and translated in errors.cpp.
#pragma once

#include <stdexcept>
#include <string>

namespace springbok::python {

// A run the caller asked to raise on divergence diverged: springbok.DivergedError.
class Diverged : public std::runtime_error {
 public:
  Diverged(const std::string& cause, double time) : std::runtime_error("diverged: " + cause), time_(time) {}
  double time() const { return time_; }  // [s]

 private:
  double time_;
};

// A file that cannot be opened, as Python's OSError(errno, message): FileNotFoundError for ENOENT.
class FileError : public std::runtime_error {
 public:
  FileError(const std::string& message, int error_number) : std::runtime_error(message), errno_(error_number) {}
  int error_number() const { return errno_; }

 private:
  int errno_;
};

}  // namespace springbok::python
