// Thread-local replacements for ODE's random number functions (see ode_runtime.h for why).
// Same algorithm as ODE 0.16's misc.cpp, so behaviour matches a single-threaded ODE run;
// only the state is per thread instead of per process.
#include <ode/ode.h>

#include <cstdint>

#include "core/sim/ode_runtime.h"

namespace {
thread_local std::uint32_t random_state = 0;
thread_local std::uint64_t random_draws = 0;
}  // namespace

extern "C" {

unsigned long dRand() {
  ++random_draws;
  random_state = static_cast<std::uint32_t>(1664525UL * random_state + 1013904223UL);
  return random_state;
}

unsigned long dRandGetSeed() {
  return random_state;
}

void dRandSetSeed(unsigned long s) {
  random_state = static_cast<std::uint32_t>(s);
}

int dRandInt(int n) {
  // ODE 0.16: scale a 32-bit draw into [0, n) with a 64-bit multiply.
  const std::uint64_t r = dRand();
  return static_cast<int>((r * static_cast<std::uint64_t>(n)) >> 32);
}

dReal dRandReal() {
  return static_cast<dReal>(dRand()) / static_cast<dReal>(0xffffffffUL);
}

}  // extern "C"

namespace sg {

std::uint32_t ode_random_state() {
  return random_state;
}
void set_ode_random_state(std::uint32_t s) {
  random_state = s;
}
std::uint64_t ode_random_draws() {
  return random_draws;
}

}  // namespace sg
