#pragma once
/// Webcast telemetry as published for SpaceX flights (data/telemetry/falcon9-ses9/raw.json):
/// JSON {"time": [s], "velocity": [m/s], "altitude": [km]} read from the webcast's on-screen
/// overlay, Earth-relative speed and altitude only (no position, direction or attitude),
/// quantised by the display (1 km/h, 0.1 km). Read into SI values with every sample checked:
/// the reconstruction (thesis Ch. 4) differentiates these, so a wrong unit or a repeated time
/// must be refused here, never become a silent zero or infinity later.
#include <stdexcept>
#include <string>
#include <vector>

namespace fp::tracking {

/// A tracking file that cannot be used: the file, where in it (a key and index, or a byte
/// offset) and what is wrong.
class TrackError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A span without a sample (the webcast cut away, the overlay hidden): a break, never bridged.
struct Gap {
  double start = 0, end = 0;  ///< s: the samples on either side
};

struct SpeedAltitudeTrack {
  std::vector<double> time;      ///< s after liftoff, strictly increasing
  std::vector<double> speed;     ///< m/s, Earth-relative, >= 0
  std::vector<double> altitude;  ///< m (the webcast's altitude; its datum is not stated)
  std::vector<Gap> gaps;         ///< spans longer than WebcastOptions::max_gap
};

struct WebcastOptions {
  double max_gap = 5.0;  ///< s: a longer span without a sample is a gap
};

/// Throws TrackError for: a file that cannot be read; JSON that does not parse (with its byte
/// offset); a key missing or not an array of numbers; arrays of different lengths; a null, NaN
/// or infinite entry; times not strictly increasing (a duplicate named as such); fewer than 2
/// samples; a negative speed or altitude below -1 km; and units that cannot be right: the
/// altitude changing faster than the speed allows over any 10 s (an altitude in metres read as
/// km climbs 1 000 times too fast; a speed in km/s is 1 000 times too slow), the message naming
/// the span and both figures.
SpeedAltitudeTrack read_webcast_telemetry(const std::string& path, const WebcastOptions& options = {});
/// The same from JSON text; `name` names it in messages.
SpeedAltitudeTrack parse_webcast_telemetry(const std::string& json, const std::string& name,
                                           const WebcastOptions& options = {});

}  // namespace fp::tracking
