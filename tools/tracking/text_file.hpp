#pragma once
/// The whole of a tracking file as text, for the readers that parse it from a string.
#include <string>

namespace fp::tracking {

/// Throws TrackError ("PATH: cannot be read") if the file cannot be opened.
std::string read_text_file(const std::string& path);

}  // namespace fp::tracking
