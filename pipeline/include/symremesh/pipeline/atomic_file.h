// Nothing is ever lost: outputs are written to a temporary file beside the target and renamed over
// it only when complete, and output paths are checked before any work starts.
#pragma once

#include <functional>
#include <iosfwd>
#include <string>

namespace symremesh {

// Checks, before any work, that `path` can be created: its folder exists and is writable, it is
// not a directory, and it does not exist unless `overwrite`. Throws OutputError otherwise.
void checkOutputPath(const std::string& path, bool overwrite);

// Calls `write` on a binary stream to a temporary file in the folder of `path`, flushes it and
// renames it to `path`. On any exception (from `write` or from I/O) the temporary file is removed,
// `path` is untouched and the exception propagates (I/O failures as OutputError).
void writeFileAtomically(const std::string& path, const std::function<void(std::ostream&)>& write);

// Same for text content.
void writeTextFileAtomically(const std::string& path, const std::string& text);

}  // namespace symremesh
