#include <ostream>

#include "export/exports.hpp"
#include "export/features.hpp"
#include "export/text.hpp"

namespace fp::exports {

void write_csv(std::ostream& o, const assessment::Assessment& a, const ExportOptions& options) {
  using detail::csv_field;
  using detail::number;
  o << "run,class,mode,window,failure_time_s,impact_time_s,weight,latitude_deg,longitude_deg,kinetic_energy_J,mass_kg,"
       "casualty_area_m2,counted,downrange_m,crossrange_m,kept\n";
  const ImpactSelection selection = detail::selection_for(a, options);
  for (std::size_t n = 0; n < selection.impacts.size(); ++n) {
    const auto& im = a.impacts[selection.impacts[n]];
    const std::string ll = detail::lon_lat(im.point, ",");
    const auto comma = ll.find(',');
    o << im.run << ',' << csv_field(a.classes[im.cls].name) << ',' << csv_field(a.modes[im.mode].name) << ','
      << csv_field(im.window >= 0 ? a.windows[im.window].label : "outside") << ',' << number(im.failure_time, 12) << ','
      << number(im.time, 12) << ',' << number(im.weight, 12) << ',' << ll.substr(comma + 1) << ',' << ll.substr(0, comma)
      << ',' << number(im.kinetic_energy, 10) << ',' << number(im.mass, 10) << ',' << number(im.casualty_area, 10) << ','
      << (im.counted ? 1 : 0) << ',' << number(im.downrange, 10) << ',' << number(im.crossrange, 10) << ','
      << to_string(selection.kept[n]) << '\n';
  }
}

}  // namespace fp::exports
