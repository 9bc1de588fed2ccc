// The one error type for bad user input: a file (or argument) and the line where it is wrong.
// Every loader in sensegraph throws it; the command line turns it into "file:line: reason" and
// exit code 2, the app into a message that leaves the open document untouched.
#pragma once

#include <stdexcept>
#include <string>

namespace sg {

class InputError : public std::runtime_error {
 public:
  // line is 1-based; 0 means "the file as a whole" (e.g. it cannot be opened).
  InputError(std::string file, int line, std::string reason);

  const std::string& file() const { return file_; }
  int line() const { return line_; }
  const std::string& reason() const { return reason_; }

 private:
  std::string file_;
  int line_;
  std::string reason_;
};

}  // namespace sg
