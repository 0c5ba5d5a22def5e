#pragma once

/// @file
/// Aerodynamic geometry of one axisymmetric body (the core vehicle or one strap-on): nose,
/// cylinders and conical transitions aft of it, an optional fin set, and the nozzle exit area
/// that the powered base drag needs. Validated once; the derived areas, lengths and centroids
/// are computed in the constructor so that the drag and force kernels only read numbers.
///
/// Stations are metres aft of the core vehicle's nose tip (DESIGN.md section 1; body x = -s).

#include <array>
#include <cstddef>
#include <vector>

namespace fp::aero {

/// Nose shapes of the thesis's centre-of-pressure model (Barrowman, "Nose" paragraph).
enum class NoseShape {
  cone,           ///< straight cone; Barrowman x_cp = 2/3 L_N
  tangent_ogive,  ///< tangent ogive; Barrowman x_cp = 0.466 L_N (linear fit of his Eq. 37)
  paraboloid,     ///< paraboloid of revolution r = R sqrt(x/L_N); Barrowman x_cp = L_N / 2
};

/// One body section aft of the nose (or of the previous section): a cylinder if its aft
/// diameter equals the diameter at its front, otherwise a conical shoulder (growing) or
/// boattail (shrinking).
struct BodySection {
  double length = 0.0;        ///< m, > 0
  double aft_diameter = 0.0;  ///< m, > 0
};

/// A set of identical trapezoidal fins equally spaced around the body (thesis Fig. 3-10;
/// Barrowman's symbols in brackets).
struct FinSet {
  int count = 0;                          ///< number of fins [N]: 3, 4 or 6 (thesis Eq. 3-113)
  double root_chord = 0.0;                ///< m [C_R], > 0
  double tip_chord = 0.0;                 ///< m [C_T], >= 0
  double span = 0.0;                      ///< m, exposed semispan from the body surface [S], > 0
  double leading_edge_sweep_length = 0.0; ///< m, axial distance root LE -> tip LE [X_R]
  double thickness = 0.0;                 ///< m, flat-plate thickness, >= 0 and < root chord
  double root_leading_edge_station = 0.0; ///< m, station of the root-chord leading edge [X_B]
};

/// Input of BodyGeometry: plain values as the configuration gives them.
struct BodyShape {
  double nose_station = 0.0;  ///< m, station of this body's nose tip (0 for the core)
  NoseShape nose_shape = NoseShape::cone;
  double nose_length = 0.0;    ///< m [L_N], > 0
  double nose_diameter = 0.0;  ///< m, diameter at the nose base [d]: the reference diameter
  std::vector<BodySection> sections;  ///< fore to aft, at most BodyGeometry::kMaxSections
  FinSet fins;                        ///< count == 0: no fins
  double nozzle_exit_area = 0.0;      ///< m^2 [A_e], total of the nozzles in the base, >= 0
};

/// Validated body geometry with the quantities derived once.
///
/// Reference diameter and area: the nose-base diameter d and pi d^2/4. This is Barrowman's
/// reference ("d = diameter at base of nose", used by thesis Eqs. 3-108..3-112) and the
/// thesis's drag reference (Appendix A `Ref_A = (pi/4) D^2` of each body). All coefficients of
/// this library are referred to it.
///
/// A value type without heap storage (copying is allocation-free).
class BodyGeometry {
 public:
  static constexpr std::size_t kMaxSections = 8;

  /// @throws std::invalid_argument with a message naming the offending value for
  /// non-finite, non-positive or inconsistent input (see the field comments of BodyShape;
  /// fins must start on the body; the exit area must fit in the base).
  explicit BodyGeometry(const BodyShape& shape);

  // Input values.
  double nose_station() const noexcept { return nose_station_; }    ///< m
  NoseShape nose_shape() const noexcept { return nose_shape_; }
  double nose_length() const noexcept { return nose_length_; }      ///< m
  std::size_t section_count() const noexcept { return section_count_; }
  const BodySection& section(std::size_t i) const noexcept { return sections_[i]; }
  bool has_fins() const noexcept { return fins_.count > 0; }
  const FinSet& fins() const noexcept { return fins_; }
  double nozzle_exit_area() const noexcept { return nozzle_exit_area_; }  ///< m^2

  // Derived values.
  double reference_diameter() const noexcept { return reference_diameter_; }  ///< m
  double reference_area() const noexcept { return reference_area_; }          ///< m^2
  double length() const noexcept { return length_; }  ///< m, nose tip to base [L]
  double base_station() const noexcept { return nose_station_ + length_; }    ///< m
  double base_diameter() const noexcept { return base_diameter_; }            ///< m
  double base_area() const noexcept { return base_area_; }                    ///< m^2
  double fineness_ratio() const noexcept { return length_ / reference_diameter_; }  ///< L/d
  /// m^2, wetted area of the body of revolution (base excluded), fins excluded.
  double body_wetted_area() const noexcept { return body_wetted_area_; }
  /// m^2, projected side (planform) area of the body, integral of d(s) ds; fins excluded.
  double planform_area() const noexcept { return planform_area_; }
  /// m, station of the centroid of the body planform.
  double planform_centroid_station() const noexcept { return planform_centroid_station_; }
  /// m, body diameter at the fin root leading edge (2 R of thesis Eq. 3-113); 0 without fins.
  double fin_body_diameter() const noexcept { return fin_body_diameter_; }
  double fin_area() const noexcept { return fin_area_; }  ///< m^2, one side of one fin
  /// m, length of the fin mid-chord line [L_F]: sqrt(S^2 + (X_R + C_T/2 - C_R/2)^2).
  double fin_mid_chord_length() const noexcept { return fin_mid_chord_length_; }
  /// m, mean aerodynamic chord (2/3)(C_R + C_T - C_R C_T/(C_R + C_T)) (Barrowman Eq. 69).
  double fin_mean_aerodynamic_chord() const noexcept { return fin_mac_; }
  double fin_leading_edge_sweep() const noexcept { return fin_sweep_; }  ///< rad, atan(X_R/S)
  double cos_fin_leading_edge_sweep() const noexcept { return cos_fin_sweep_; }  ///< 1 without fins
  /// Bonney's nose factor of the wave drag, (atan(0.5 / (L_N/d)))^1.69 (thesis lines 3541-3557),
  /// a constant of the shape formed once rather than in every drag evaluation.
  double nose_wave_factor() const noexcept { return nose_wave_factor_; }
  /// m^2, total wetted area of the fins (both faces of every fin).
  double fin_wetted_area() const noexcept { return 2.0 * fins_.count * fin_area_; }

  /// m, body diameter at a station (0 outside the body).
  double diameter_at(double station) const noexcept;

 private:
  double nose_station_;
  NoseShape nose_shape_;
  double nose_length_;
  std::array<BodySection, kMaxSections> sections_{};
  std::size_t section_count_ = 0;
  FinSet fins_;
  double nozzle_exit_area_;

  double reference_diameter_ = 0.0;
  double reference_area_ = 0.0;
  double length_ = 0.0;
  double base_diameter_ = 0.0;
  double base_area_ = 0.0;
  double body_wetted_area_ = 0.0;
  double planform_area_ = 0.0;
  double planform_centroid_station_ = 0.0;
  double fin_body_diameter_ = 0.0;
  double fin_area_ = 0.0;
  double fin_mid_chord_length_ = 0.0;
  double fin_mac_ = 0.0;
  double fin_sweep_ = 0.0;
  double cos_fin_sweep_ = 1.0;
  double nose_wave_factor_ = 0.0;
};

/// Nose radius at distance x aft of the nose tip, for the shapes above [m]; 0 <= x <= L_N.
/// Tangent ogive: rho = (R^2 + L^2)/(2R), r = sqrt(rho^2 - (L - x)^2) + R - rho.
double nose_radius(NoseShape shape, double nose_length, double base_radius, double x) noexcept;

}  // namespace fp::aero
