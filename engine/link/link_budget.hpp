#pragma once
/// \file
/// One radio link between the vehicle and a far end (a ground station or a relay satellite) at
/// one instant: the geometry (range, elevation, Earth blockage, the station's elevation mask),
/// the look angles of the far end in body axes and the vehicle antennas' gain there, free-space
/// path loss, the plume's attenuation while a motor burns, and the margin
///   margin = EIRP + 30 + G_vehicle + G_far - L_fs - losses - plume - threshold   (dBm, dB)
/// with EIRP the far end's (uplink; G_far 0) or the vehicle transmitter's power (downlink; G_far
/// the far end's receive gain), or for a telemetry receiver given by its G/T and required C/N0
///   margin = EIRP + G_vehicle - L_fs - losses - plume + G/T - 10 log10 k - C/N0_req   (dB). The same function serves both directions: reciprocity makes the
/// path and the vehicle antenna's gain the same either way.
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "earth/ellipsoid.hpp"
#include "link/antenna_pattern.hpp"
#include "link/look_angles.hpp"

namespace fp::link {

/// A ground station: its place and its horizon.
struct GroundStation {
  std::string name;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< ECEF, m
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();       ///< geodetic vertical
  Eigen::Matrix3d ned_from_ecef = Eigen::Matrix3d::Identity();
  double min_elevation = 0;  ///< rad
  /// (azimuth rad ascending in [0, 2 pi), minimum elevation rad), interpolated linearly and
  /// periodically in azimuth; empty: min_elevation alone.
  std::vector<std::pair<double, double>> mask;
  static GroundStation at(std::string name, const earth::Geodetic& where, const earth::Ellipsoid& shape,
                          double min_elevation = 0);
  /// The lowest elevation the station sees at an azimuth: the larger of min_elevation and the mask.
  double mask_elevation(double azimuth) const;
};

/// Attenuation (dB) of the exhaust plume against the angle (rad) between the line of sight
/// from the vehicle to the far end and the aft axis -X, interpolated linearly, held at the ends.
struct PlumeTable {
  std::vector<double> angle, attenuation_db;
  bool empty() const { return angle.empty(); }
  double at(double angle_from_aft) const;
};

/// How the vehicle's antennas feed one receiver: the best antenna's gain (a switched or
/// diversity-selected receiver), or the antennas' powers summed (the average of a hybrid
/// combiner over the random relative phase of its inputs; the instantaneous combined gain
/// swings between that sum's nulls and peaks with the path difference, which a link budget does
/// not resolve).
enum class Combining { best, power_sum };

/// The gain (dBi) of the antennas along (theta, phi) as `how` combines them (0 dBi for none).
double combined_gain_dbi(const std::vector<const AntennaPattern*>& antennas, Combining how, double theta, double phi);

/// 10 log10 of Boltzmann's constant, dBW/(K Hz) (CODATA 2018, exact k = 1.380649e-23 J/K).
constexpr double kBoltzmannDb = -228.5991631;

struct LinkBudget {
  double frequency_hz = 0;
  double eirp_dbw = 0;       ///< the far end's EIRP (uplink), or the vehicle transmitter's power
  double far_gain_dbi = 0;   ///< the far end's receive gain (downlink); 0 for an uplink
  double losses_db = 0;      ///< cables, polarisation, pointing: everything not modelled below
  double threshold_dbm = 0;  ///< the receiver's required power
  /// A telemetry link judged by its carrier-to-noise density instead: the far end's G/T (dB/K)
  /// and the required C/N0 (dB-Hz); margin = EIRP + G_vehicle - L_fs - losses - plume + G/T
  /// - 10 log10 k - required C/N0 (far_gain_dbi and threshold_dbm unused).
  bool by_cn0 = false;
  double g_over_t_dbk = 0, required_cn0_dbhz = 0;
  Combining combining = Combining::best;
  PlumeTable plume;
  double grazing_height = 0;  ///< m above the ellipsoid a ray must clear
};

struct LinkSample {
  bool visible = false;  ///< above the station's mask and clear of the Earth
  double margin_db = 0;  ///< -inf when not visible
  double range_m = 0, elevation = 0, theta = 0, phi = 0;  ///< elevation at the station (rad; NaN for a relay)
  double gain_dbi = 0, path_loss_db = 0, plume_db = 0;
};

/// The link from `far` (ECEF) to the vehicle at `vehicle` (ECEF) with attitude C_BG (body
/// components from ECEF ones), the station's horizon applied when `station` is given, the plume
/// when `plume_on` (a motor burning).
LinkSample evaluate(const LinkBudget& budget, const Eigen::Vector3d& far, const GroundStation* station,
                    const std::vector<const AntennaPattern*>& antennas, const Eigen::Vector3d& vehicle,
                    const Eigen::Matrix3d& c_bg, bool plume_on, const earth::Ellipsoid& shape);
/// evaluate()'s margin_db alone, the antennas not consulted when the far end is out of view (an
/// observer's hot path).
double margin_db(const LinkBudget& budget, const Eigen::Vector3d& far, const GroundStation* station,
                 const std::vector<const AntennaPattern*>& antennas, const Eigen::Vector3d& vehicle,
                 const Eigen::Matrix3d& c_bg, bool plume_on, const earth::Ellipsoid& shape);

}  // namespace fp::link
