#include "keyframes/io/input_error.h"

namespace sg {

namespace {
std::string format_message(const std::string& file, int line, const std::string& reason) {
  if (line > 0) return file + ":" + std::to_string(line) + ": " + reason;
  return file + ": " + reason;
}
}  // namespace

InputError::InputError(std::string file, int line, std::string reason)
    : std::runtime_error(format_message(file, line, reason)),
      file_(std::move(file)),
      line_(line),
      reason_(std::move(reason)) {}

}  // namespace sg
