#pragma once
// A text file written beside its target and renamed over it: a reader never sees half of it,
// and a failed write leaves the previous file.
#include <string>

namespace chipdem::studies {

// Throws h5::IoError (the project's output error) naming the file when it cannot be written.
void writeTextFileAtomically(const std::string& path, const std::string& text);

}  // namespace chipdem::studies
