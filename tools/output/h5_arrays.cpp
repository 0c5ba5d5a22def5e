#include "output/h5_arrays.hpp"

#include <algorithm>
#include <stdexcept>

#include "output/h5_helpers.hpp"

namespace fp::output {

void write_array(H5::Group& g, const std::string& name, const std::vector<double>& data,
                 const std::vector<hsize_t>& dims, const std::string& units, const std::string& description) {
  hsize_t total = 1;
  for (hsize_t d : dims) total *= d;
  if (total != data.size())
    throw std::logic_error(name + ": " + std::to_string(data.size()) + " values for " + std::to_string(total) + " cells");
  const H5::DataSpace space(static_cast<int>(dims.size()), dims.data());
  H5::DSetCreatPropList props;
  if (total >= 4096) {
    // Chunks of whole trailing dimensions, about 64 k values, along the leading ones.
    std::vector<hsize_t> chunk(dims);
    hsize_t size = total;
    for (std::size_t k = 0; k + 1 < chunk.size() && size > 65536; ++k) {
      const hsize_t rest = size / chunk[k];
      chunk[k] = std::max<hsize_t>(1, 65536 / std::max<hsize_t>(rest, 1));
      size = rest * chunk[k];
    }
    if (chunk.size() == 1) chunk[0] = std::min<hsize_t>(chunk[0], 65536);
    props.setChunk(static_cast<int>(chunk.size()), chunk.data());
    props.setShuffle();
    props.setDeflate(4);
  }
  H5::DataSet d = g.createDataSet(name, H5::PredType::NATIVE_DOUBLE, space, props);
  if (total > 0) d.write(data.data(), H5::PredType::NATIVE_DOUBLE);
  write_attribute(d, "units", units);
  write_attribute(d, "description", description);
}

void write_scalar(H5::Group& g, const std::string& name, double value, const std::string& units,
                  const std::string& description) {
  H5::DataSet d = g.createDataSet(name, H5::PredType::NATIVE_DOUBLE, H5::DataSpace(H5S_SCALAR));
  d.write(&value, H5::PredType::NATIVE_DOUBLE);
  write_attribute(d, "units", units);
  write_attribute(d, "description", description);
}

std::vector<double> read_array(const H5::Group& g, const std::string& name, std::vector<hsize_t>& dims) {
  const H5::DataSet d = g.openDataSet(name);
  const H5::DataSpace s = d.getSpace();
  dims.assign(static_cast<std::size_t>(s.getSimpleExtentNdims()), 0);
  if (!dims.empty()) s.getSimpleExtentDims(dims.data());
  std::vector<double> out(static_cast<std::size_t>(s.getSimpleExtentNpoints()));
  if (!out.empty()) d.read(out.data(), H5::PredType::NATIVE_DOUBLE);
  return out;
}

std::vector<double> read_values(const H5::Group& g, const std::string& name, std::size_t count) {
  std::vector<hsize_t> dims;
  std::vector<double> v = read_array(g, name, dims);
  if (v.size() != count)
    throw std::runtime_error(name + " holds " + std::to_string(v.size()) + " values, expected " + std::to_string(count));
  return v;
}

}  // namespace fp::output
