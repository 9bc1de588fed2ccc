// Reading a whole input file for a loader, with the checks every loader needs before parsing:
// the path opens, is not a folder, and is not absurdly large. A wrong path (a video, a log, a
// disk image) is then one InputError instead of minutes of reading and an out-of-memory kill.
#pragma once

#include <cstddef>
#include <string>

namespace sg {

// The largest file any sensegraph loader reads (motion, graph, side file, results, URDF). The
// biggest real ones are graph traces of a few MiB; docs/errors.md gives the limits.
inline constexpr std::size_t kMaxInputFileBytes = std::size_t{64} << 20;

// Reads the file at path whole. Throws InputError(path, 0, reason) when it cannot be opened or
// read, is a folder, or holds more than max_bytes (checked on the size before reading, and on
// what is read for pipes and /proc files, whose size says nothing).
std::string read_input_file(const std::string& path, std::size_t max_bytes = kMaxInputFileBytes);

}  // namespace sg
