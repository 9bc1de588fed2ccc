// Fuzzes the condition spec parser, Condition::parse() (--condition, the experiment panel,
// the UI script's `condition`). Bad input must end in sg::InputError; an accepted spec must
// have a canonical form that parses again to the same canonical form, since results files
// store conditions by that text.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "core/sim/condition.h"
#include "keyframes/io/input_error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view spec(reinterpret_cast<const char*>(data), size);
  sg::Condition condition;
  try {
    condition = sg::Condition::parse(spec, "--condition");
  } catch (const sg::InputError&) {
    return 0;
  }
  const std::string canonical = condition.to_string();
  if (sg::Condition::parse(canonical, "canonical").to_string() != canonical) std::abort();
  return 0;
}
