#include "aero/body_geometry.hpp"

#include <cmath>
#include <mutex>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

namespace fp::aero {
namespace {

constexpr double kPi = std::numbers::pi;

void require(bool ok, const std::string& what, double value) {
  if (!ok) {
    throw std::invalid_argument("aero::BodyGeometry: " + what + " (got " +
                                std::to_string(value) + ")");
  }
}

bool positive(double v) { return std::isfinite(v) && v > 0.0; }

// Polyline integrals of the nose profile (setup time only): wetted area as a sum of frustums,
// planform area and its first moment about the nose tip as trapezoids. Second-order accurate;
// with 4096 segments the relative error is below 1e-6 for the three shapes.
struct NoseIntegrals {
  double wetted = 0.0;
  double planform = 0.0;
  double planform_moment = 0.0;  // integral of x d(x) dx from the nose tip
};

NoseIntegrals integrate_nose(NoseShape shape, double length, double radius) {
  constexpr int kSegments = 4096;
  NoseIntegrals out;
  double x0 = 0.0;
  double r0 = nose_radius(shape, length, radius, 0.0);
  for (int i = 1; i <= kSegments; ++i) {
    const double x1 = length * i / kSegments;
    const double r1 = nose_radius(shape, length, radius, x1);
    const double dx = x1 - x0;
    out.wetted += kPi * (r0 + r1) * std::hypot(dx, r1 - r0);
    const double strip = (r0 + r1) * dx;  // d = 2r, trapezoid (d0 + d1)/2 dx
    out.planform += strip;
    // centroid of the trapezoid strip from x0: dx (d0 + 2 d1) / (3 (d0 + d1))
    const double xc = (r0 + r1) > 0.0 ? x0 + dx * (r0 + 2.0 * r1) / (3.0 * (r0 + r1)) : x0;
    out.planform_moment += strip * xc;
    x0 = x1;
    r0 = r1;
  }
  return out;
}

/// integrate_nose, computed once per nose: a campaign's dispersed runs rebuild every body's
/// geometry from its configuration (their noses do not change), and the 4096 segments of each
/// would otherwise cost more than a run's aerodynamics. Bit-identical to integrating anew.
NoseIntegrals nose_integrals(NoseShape shape, double length, double radius) {
  struct Entry {
    NoseShape shape;
    double length, radius;
    NoseIntegrals value;
  };
  static std::mutex mutex;
  static std::vector<Entry> known;
  {
    const std::lock_guard<std::mutex> lock(mutex);
    for (const Entry& e : known)
      if (e.shape == shape && e.length == length && e.radius == radius) return e.value;
  }
  const NoseIntegrals value = integrate_nose(shape, length, radius);
  const std::lock_guard<std::mutex> lock(mutex);
  if (known.size() < 256) known.push_back({shape, length, radius, value});  // a bound for dispersed noses
  return value;
}

}  // namespace

double nose_radius(NoseShape shape, double nose_length, double base_radius, double x) noexcept {
  if (x <= 0.0) return 0.0;
  if (x >= nose_length) return base_radius;
  const double t = x / nose_length;
  switch (shape) {
    case NoseShape::cone:
      return base_radius * t;
    case NoseShape::paraboloid:
      return base_radius * std::sqrt(t);
    case NoseShape::tangent_ogive: {
      const double rho = (base_radius * base_radius + nose_length * nose_length) /
                         (2.0 * base_radius);
      const double u = nose_length - x;
      return std::sqrt(rho * rho - u * u) + base_radius - rho;
    }
  }
  return 0.0;
}

BodyGeometry::BodyGeometry(const BodyShape& s)
    : nose_station_(s.nose_station),
      nose_shape_(s.nose_shape),
      nose_length_(s.nose_length),
      fins_(s.fins),
      nozzle_exit_area_(s.nozzle_exit_area) {
  require(std::isfinite(s.nose_station) && s.nose_station >= 0.0,
          "nose station must be finite and >= 0 m", s.nose_station);
  require(s.nose_shape == NoseShape::cone || s.nose_shape == NoseShape::tangent_ogive ||
              s.nose_shape == NoseShape::paraboloid,
          "unknown nose shape", static_cast<double>(static_cast<int>(s.nose_shape)));
  require(positive(s.nose_length), "nose length must be finite and > 0 m", s.nose_length);
  require(positive(s.nose_diameter), "nose base diameter must be finite and > 0 m",
          s.nose_diameter);
  require(s.sections.size() <= kMaxSections,
          "at most " + std::to_string(kMaxSections) + " body sections are supported",
          static_cast<double>(s.sections.size()));

  reference_diameter_ = s.nose_diameter;
  reference_area_ = kPi * reference_diameter_ * reference_diameter_ / 4.0;
  nose_wave_factor_ = std::pow(std::atan(0.5 / (s.nose_length / reference_diameter_)), 1.69);

  const double r_nose = 0.5 * s.nose_diameter;
  const NoseIntegrals nose = nose_integrals(s.nose_shape, s.nose_length, r_nose);
  body_wetted_area_ = nose.wetted;
  planform_area_ = nose.planform;
  double planform_moment = nose.planform_moment;  // about this body's nose tip

  double x = s.nose_length;  // from this body's nose tip
  double d_front = s.nose_diameter;
  section_count_ = s.sections.size();
  for (std::size_t i = 0; i < section_count_; ++i) {
    const BodySection& sec = s.sections[i];
    const std::string which = "section " + std::to_string(i) + ": ";
    require(positive(sec.length), which + "length must be finite and > 0 m", sec.length);
    require(positive(sec.aft_diameter), which + "aft diameter must be finite and > 0 m",
            sec.aft_diameter);
    sections_[i] = sec;
    const double d1 = d_front;
    const double d2 = sec.aft_diameter;
    const double l = sec.length;
    body_wetted_area_ += kPi * 0.5 * (d1 + d2) * std::hypot(l, 0.5 * (d1 - d2));
    const double area = 0.5 * (d1 + d2) * l;
    planform_area_ += area;
    planform_moment += area * (x + l * (d1 + 2.0 * d2) / (3.0 * (d1 + d2)));
    x += l;
    d_front = d2;
  }
  length_ = x;
  base_diameter_ = d_front;
  base_area_ = kPi * base_diameter_ * base_diameter_ / 4.0;
  planform_centroid_station_ = nose_station_ + planform_moment / planform_area_;

  require(std::isfinite(s.nozzle_exit_area) && s.nozzle_exit_area >= 0.0,
          "nozzle exit area must be finite and >= 0 m^2", s.nozzle_exit_area);
  require(s.nozzle_exit_area <= base_area_,
          "nozzle exit area must not exceed the base area " + std::to_string(base_area_) +
              " m^2",
          s.nozzle_exit_area);

  const FinSet& f = s.fins;
  require(f.count == 0 || f.count == 3 || f.count == 4 || f.count == 6,
          "fin count must be 0, 3, 4 or 6 (thesis Eq. 3-113 gives the interference factor "
          "only for 3, 4 and 6 fins)",
          f.count);
  if (f.count > 0) {
    require(positive(f.root_chord), "fin root chord must be finite and > 0 m", f.root_chord);
    require(std::isfinite(f.tip_chord) && f.tip_chord >= 0.0,
            "fin tip chord must be finite and >= 0 m", f.tip_chord);
    require(positive(f.span), "fin span must be finite and > 0 m", f.span);
    require(std::isfinite(f.leading_edge_sweep_length),
            "fin leading-edge sweep length must be finite", f.leading_edge_sweep_length);
    require(std::isfinite(f.thickness) && f.thickness >= 0.0 && f.thickness < f.root_chord,
            "fin thickness must be finite, >= 0 and smaller than the root chord", f.thickness);
    require(std::isfinite(f.root_leading_edge_station) &&
                f.root_leading_edge_station >= nose_station_ &&
                f.root_leading_edge_station < base_station(),
            "fin root leading edge must lie on the body, between stations " +
                std::to_string(nose_station_) + " and " + std::to_string(base_station()) + " m",
            f.root_leading_edge_station);
    fin_body_diameter_ = diameter_at(f.root_leading_edge_station);
    fin_area_ = 0.5 * (f.root_chord + f.tip_chord) * f.span;
    fin_mid_chord_length_ = std::hypot(
        f.span, f.leading_edge_sweep_length + 0.5 * f.tip_chord - 0.5 * f.root_chord);
    const double sum = f.root_chord + f.tip_chord;
    fin_mac_ = (2.0 / 3.0) * (sum - f.root_chord * f.tip_chord / sum);
    fin_sweep_ = std::atan2(f.leading_edge_sweep_length, f.span);
    cos_fin_sweep_ = std::cos(fin_sweep_);
  } else {
    fins_ = FinSet{};
  }
}

double BodyGeometry::diameter_at(double station) const noexcept {
  double x = station - nose_station_;
  if (!(x >= 0.0) || x > length_) return 0.0;
  if (x <= nose_length_) {
    return 2.0 * nose_radius(nose_shape_, nose_length_, 0.5 * reference_diameter_, x);
  }
  x -= nose_length_;
  double d_front = reference_diameter_;
  for (std::size_t i = 0; i < section_count_; ++i) {
    const BodySection& sec = sections_[i];
    if (x <= sec.length) return d_front + (sec.aft_diameter - d_front) * (x / sec.length);
    x -= sec.length;
    d_front = sec.aft_diameter;
  }
  return base_diameter_;
}

}  // namespace fp::aero
