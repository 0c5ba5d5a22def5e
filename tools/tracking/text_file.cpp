#include "tracking/text_file.hpp"

#include <fstream>
#include <sstream>

#include "tracking/webcast_telemetry.hpp"

namespace fp::tracking {

std::string read_text_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw TrackError(path + ": cannot be read");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace fp::tracking
