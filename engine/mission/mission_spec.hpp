#pragma once
/// A mission as plain, validated values (SI, radians). The config library fills it from YAML;
/// the engine builds a simulation from it and never sees YAML.
#include <Eigen/Core>
#include <string>
#include <vector>

#include <memory>

#include "frames/attitude.hpp"
#include "gravity/coefficients.hpp"
#include "propagation/settings.hpp"
#include "time/epoch.hpp"

namespace fp::mission {

struct GravitySpec {
  enum class Kind { point_mass, zonal, spherical_harmonics };
  Kind kind = Kind::zonal;
  std::string file;  ///< coefficient file (.cof or .gfc) for spherical_harmonics
  int degree = 6;    ///< zonal: highest J (2..6); spherical harmonics: degree
  int order = 6;     ///< spherical harmonics: order (<= degree)
  /// The file's coefficients when the loader has read them already (shared, read-only).
  std::shared_ptr<const gravity::Coefficients> coefficients;
};

struct AtmosphereSpec {
  enum class Kind { none, us76, exponential };
  Kind kind = Kind::us76;
  double surface_density = 1.225;  ///< kg/m^3 (exponential)
  double scale_height = 7200.0;    ///< m (exponential)
  double temperature = 288.15;     ///< K (exponential: isothermal)
  /// Multiplier of the model's density (a dispersion of the day's atmosphere); pressure, and so
  /// the thrust's back-pressure loss, and the speed of sound are unchanged.
  double density_scale = 1.0;
};

struct WindPoint {
  double altitude = 0.0;  ///< m, geometric
  double east = 0.0;      ///< m/s, towards east
  double north = 0.0;     ///< m/s, towards north
};

struct EnvironmentSpec {
  enum class Shape { wgs84, sphere };
  Shape shape = Shape::wgs84;
  double sphere_radius = 6371008.8;  ///< m
  bool rotation = true;
  double ut1_minus_utc = 0.0;  ///< s
  GravitySpec gravity;
  AtmosphereSpec atmosphere;
  std::vector<WindPoint> wind;
  double terrain_height = 0.0;  ///< m above the surface where impact is declared
};

struct InitialStateSpec {
  double latitude = 0.0;           ///< rad, geodetic
  double longitude = 0.0;          ///< rad
  double altitude = 0.0;           ///< m above the surface
  double speed = 0.0;              ///< m/s, Earth-relative
  double flight_path_angle = 0.0;  ///< rad above the local horizontal
  double heading = 0.0;            ///< rad from north towards east
  frames::EulerAngles attitude;    ///< 3-2-1 from the launch frame V to B
  Eigen::Vector3d body_rate = Eigen::Vector3d::Zero();  ///< rad/s in B
};

struct BodySpec {
  double mass = 1.0;                                        ///< kg
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Identity();    ///< kg m^2 about the CM, B
  double reference_area = 1.0;                              ///< m^2
  std::vector<double> cd_mach{0.0};                         ///< Mach column of the C_D table
  std::vector<double> cd{0.0};                              ///< C_D column
  double lift_slope = 0.0;                                  ///< 1/rad
  double cp_offset = 0.0;                                   ///< m, + towards the nose
};

struct OutputSpec {
  double sample_interval = 1.0;  ///< s between history samples
};

struct MissionSpec {
  std::string name;
  time::Epoch epoch;
  EnvironmentSpec environment;
  InitialStateSpec initial;
  BodySpec body;
  propagation::Settings integrator;
  double max_time = 3600.0;  ///< s, end time when nothing lands
  OutputSpec output;
};

}  // namespace fp::mission
