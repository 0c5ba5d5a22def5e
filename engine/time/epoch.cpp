#include "time/epoch.hpp"

#include <erfa.h>

#include <charconv>
#include <cmath>
#include <cstdio>

namespace fp::time {
namespace {

Epoch finish(double utc1, double utc2, double ut1_minus_utc) {
  Epoch e;
  e.utc1 = utc1;
  e.utc2 = utc2;
  e.ut1_minus_utc = ut1_minus_utc;
  double tai1, tai2;
  if (eraUtctai(utc1, utc2, &tai1, &tai2) < 0) throw EpochError("UTC epoch out of ERFA's range");
  eraTaitt(tai1, tai2, &e.tt1, &e.tt2);
  if (eraUtcut1(utc1, utc2, ut1_minus_utc, &e.ut1_1, &e.ut1_2) < 0)
    throw EpochError("UTC epoch out of ERFA's range");
  return e;
}

bool read_int(std::string_view s, int& out) {
  auto r = std::from_chars(s.data(), s.data() + s.size(), out);
  return r.ec == std::errc() && r.ptr == s.data() + s.size();
}

}  // namespace

Epoch epoch_from_utc(int year, int month, int day, int hour, int minute, double second,
                     double ut1_minus_utc) {
  if (!std::isfinite(second) || !std::isfinite(ut1_minus_utc))
    throw EpochError("epoch fields must be finite numbers");
  if (std::abs(ut1_minus_utc) > 1.0) throw EpochError("UT1-UTC must be within +-1 s");
  double d1, d2;
  const int status = eraDtf2d("UTC", year, month, day, hour, minute, second, &d1, &d2);
  // ERFA: +3 both +1 and +2, +2 time is after end of day (leap second), +1 dubious year,
  // -1 bad year, -2 bad month, -3 bad day, -4 bad hour, -5 bad minute, -6 bad second.
  switch (status) {
    case -1: throw EpochError("year " + std::to_string(year) + " is outside ERFA's calendar");
    case -2: throw EpochError("month " + std::to_string(month) + " is not in 1..12");
    case -3:
      throw EpochError("day " + std::to_string(day) + " does not exist in " +
                       std::to_string(year) + "-" + std::to_string(month));
    case -4: throw EpochError("hour " + std::to_string(hour) + " is not in 0..23");
    case -5: throw EpochError("minute " + std::to_string(minute) + " is not in 0..59");
    case -6: throw EpochError("second " + std::to_string(second) + " is not in [0, 60)");
    case 2:
    case 3:
      throw EpochError("second " + std::to_string(second) +
                       " is past the end of that UTC day (no leap second there)");
    default: break;
  }
  return finish(d1, d2, ut1_minus_utc);
}

Epoch parse_utc(std::string_view iso, double ut1_minus_utc) {
  const std::string expected =
      "expected an ISO 8601 UTC time like 2004-06-15T16:40:30Z, got '" + std::string(iso) + "'";
  if (!iso.empty() && (iso.back() == 'Z' || iso.back() == 'z')) iso.remove_suffix(1);
  if (iso.size() < 19 || iso[4] != '-' || iso[7] != '-' || (iso[10] != 'T' && iso[10] != ' ') ||
      iso[13] != ':' || iso[16] != ':')
    throw EpochError(expected);
  int y, mo, d, h, mi, s;
  if (!read_int(iso.substr(0, 4), y) || !read_int(iso.substr(5, 2), mo) ||
      !read_int(iso.substr(8, 2), d) || !read_int(iso.substr(11, 2), h) ||
      !read_int(iso.substr(14, 2), mi) || !read_int(iso.substr(17, 2), s))
    throw EpochError(expected);
  double frac = 0.0;
  if (iso.size() > 19) {
    const std::string_view rest = iso.substr(19);
    if (rest[0] != '.' || rest.size() < 2) throw EpochError(expected);
    for (char c : rest.substr(1))
      if (c < '0' || c > '9') throw EpochError(expected);
    std::string digits(1, '0');  // "0" + rest, built without operator+ (GCC 12's -Wrestrict at -O3)
    digits += rest;
    frac = std::stod(digits);
  }
  return epoch_from_utc(y, mo, d, h, mi, s + frac, ut1_minus_utc);
}

Epoch add_seconds(const Epoch& epoch, double seconds) {
  double tai1, tai2, utc1, utc2;
  eraUtctai(epoch.utc1, epoch.utc2, &tai1, &tai2);
  tai2 += seconds / 86400.0;
  eraTaiutc(tai1, tai2, &utc1, &utc2);
  return finish(utc1, utc2, epoch.ut1_minus_utc);
}

std::string format_utc(const Epoch& epoch, double offset) {
  const Epoch e = offset == 0.0 ? epoch : add_seconds(epoch, offset);
  int y, mo, d, ihmsf[4];
  eraD2dtf("UTC", 3, e.utc1, e.utc2, &y, &mo, &d, ihmsf);
  char buf[40];
  std::snprintf(buf, sizeof buf, "%04d-%02d-%02dT%02d:%02d:%02d.%03dZ", y, mo, d, ihmsf[0],
                ihmsf[1], ihmsf[2], ihmsf[3]);
  return buf;
}

}  // namespace fp::time
