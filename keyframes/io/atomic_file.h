// Saving without ever leaving a half-written file: a crash, a full disk or a power cut during a
// save leaves either the old contents or the new ones at the path, never a mixture.
#pragma once

#include <string>

namespace sg {

// Writes contents to a temporary file next to path (path + ".tmp-<pid>-<counter>"), flushes it
// to disk, renames it over path and flushes the directory entry. A file that already exists at
// path keeps its permission bits. On failure the temporary is removed, whatever was at path is
// left as it was, and std::runtime_error("<path>: cannot save: <system reason>") is thrown.
//
// The rename replaces a symbolic link at path rather than the file it points to.
void write_file_atomically(const std::string& path, const std::string& contents);

}  // namespace sg
