#pragma once
// Outputs are written to a temporary name beside the target and renamed into place, so that a
// failure never leaves a half-written file (DESIGN.md §6).

#include <string>

namespace meander::io {

// Writes bytes to path atomically; creates parent folders. Throws InputError on failure.
void WriteFileAtomic(const std::string& path, const std::string& bytes);

// Creates a folder (and its parents) for outputs. Throws InputError when it cannot.
void EnsureDirectory(const std::string& path);

// Reads a whole file. Throws InputError(path, "", "cannot open ...").
std::string ReadFile(const std::string& path);

}  // namespace meander::io
