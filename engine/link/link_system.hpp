#pragma once
/// \file
/// The range's radio links as a campaign or a history file uses them: ground stations, relay
/// satellites, the vehicle's antennas and the links between the vehicle and a far end, with the
/// margins the flight safety system's command link must keep (14 CFR 417 App. D, D417.25(b):
/// 12 dB above the receiver's threshold over 95 % of the radiation sphere along the nominal
/// trajectory; 417.303(i) and 417.309(f): 12 dB under nominal conditions, 6 dB in the worst case).
/// Plain values: tools/config/link_config.hpp reads them from YAML.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "earth/ellipsoid.hpp"
#include "link/antenna_pattern.hpp"
#include "link/link_budget.hpp"
#include "link/relay.hpp"

namespace fp::link {

struct LinkDefinition {
  std::string name;
  bool command = true;   ///< an FTS command link (its margins are judged against the thresholds)
  bool uplink = true;    ///< the far end transmits, the vehicle receives
  int station = -1;      ///< the far end: a ground station (index), or
  int relay = -1;        ///< a relay satellite (index)
  LinkBudget budget;
  std::vector<int> antennas;  ///< indices into LinkSystem::antennas (empty: isotropic)
};

struct LinkSystem {
  std::vector<GroundStation> stations;
  std::vector<Relay> relays;
  std::vector<std::string> antenna_names;
  std::vector<AntennaPattern> antennas;
  std::vector<LinkDefinition> links;
  double nominal_margin_db = 12;     ///< 417.303(i), D417.25(b)
  double worst_case_margin_db = 6;   ///< 417.303(i), 417.309(f)
  earth::Ellipsoid shape = earth::Ellipsoid::wgs84();

  /// Link k at t s after the epoch, the vehicle at r_g (ECEF) with attitude C_BG, a motor
  /// burning when `plume_on`; `antennas` is patterns(k), taken once per link by a caller that
  /// evaluates many samples (nothing is allocated per sample).
  LinkSample evaluate(std::size_t k, double t, const Eigen::Vector3d& r_g, const Eigen::Matrix3d& c_bg, bool plume_on,
                      const std::vector<const AntennaPattern*>& antennas) const;
  /// evaluate()'s margin alone (-inf out of view), cheaper when the far end is out of view.
  double margin_db(std::size_t k, double t, const Eigen::Vector3d& r_g, const Eigen::Matrix3d& c_bg, bool plume_on,
                   const std::vector<const AntennaPattern*>& antennas) const;
  /// The far end's name of link k.
  const std::string& far_end(std::size_t k) const;
  /// The antennas of link k.
  std::vector<const AntennaPattern*> patterns(std::size_t k) const;
  /// D417.25(b)'s figure for link k: the gain its antennas, combined as it combines them,
  /// exceed over `fraction` of the sphere.
  double coverage_gain(std::size_t k, double fraction = 0.95) const;
};

}  // namespace fp::link
