// Framework internals: students need not read this.
// A student function broke its contract (returned an out-of-range index, ...).
// The grader reports it against that scene with the function's tag.
#pragma once

#include <stdexcept>
#include <string>

namespace shadelab {

class StudentError : public std::runtime_error {
 public:
  StudentError(const std::string& function, const std::string& what)
      : std::runtime_error(function + " " + what), function_(function) {}
  const std::string& function() const { return function_; }

 private:
  std::string function_;
};

}  // namespace shadelab
