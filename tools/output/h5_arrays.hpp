#pragma once
/// N-dimensional float64 datasets (h5_helpers.hpp writes 1-D and 2-D ones and turns an N x 1
/// matrix into a vector; these keep every stated dimension, e.g. N_g x N_f with N_f = 1).
#include <H5Cpp.h>

#include <string>
#include <vector>

namespace fp::output {

/// `data` row-major in `dims` (any rank >= 1), with attributes units and description; chunked
/// and compressed (shuffle + deflate 4) from 4096 values up.
void write_array(H5::Group& g, const std::string& name, const std::vector<double>& data,
                 const std::vector<hsize_t>& dims, const std::string& units, const std::string& description);
/// A 0-D dataset with units and description.
void write_scalar(H5::Group& g, const std::string& name, double value, const std::string& units,
                  const std::string& description);
/// Any rank; `dims` receives the shape (empty for a 0-D dataset).
std::vector<double> read_array(const H5::Group& g, const std::string& name, std::vector<hsize_t>& dims);
/// A dataset of any shape as a flat vector, checked to hold `count` values.
std::vector<double> read_values(const H5::Group& g, const std::string& name, std::size_t count);

}  // namespace fp::output
