#include "output/h5_table.hpp"

#include <stdexcept>

#include "output/h5_helpers.hpp"

namespace fp::output {
namespace {

H5::DataSet create(H5::Group& g, const std::string& name, const H5::DataType& type, std::size_t cols,
                   std::size_t block) {
  const int rank = cols == 1 ? 1 : 2;
  const hsize_t dims[2] = {0, cols}, max[2] = {H5S_UNLIMITED, cols}, chunk[2] = {block, cols};
  H5::DSetCreatPropList props;
  props.setChunk(rank, chunk);
  props.setShuffle();
  props.setDeflate(4);
  // A damaged chunk is an error on reading, not wrong numbers (HDF5 checksums fixed-size data only).
  if (type.getClass() != H5T_STRING) props.setFletcher32();
  // Rows are written a whole chunk at a time and never read back while writing: no chunk
  // cache (HDF5 keeps up to 1 MiB of every dataset's chunks otherwise, 19 MB at 3 000 runs).
  H5::DSetAccPropList access;
  access.setChunkCache(H5D_CHUNK_CACHE_NSLOTS_DEFAULT, 0, H5D_CHUNK_CACHE_W0_DEFAULT);
  return g.createDataSet(name, type, H5::DataSpace(rank, dims, max), props, access);
}

}  // namespace

H5Table::H5Table(H5::Group group, std::size_t block_rows) : group_(std::move(group)), block_(block_rows) {}

std::size_t H5Table::numeric(const std::string& name, std::size_t cols, const std::string& units,
                             const std::string& description) {
  Column c;
  c.cols = cols;
  c.dataset = create(group_, name, H5::PredType::NATIVE_DOUBLE, cols, block_);
  write_attribute(c.dataset, "units", units);
  write_attribute(c.dataset, "description", description);
  columns_.push_back(std::move(c));
  return columns_.size() - 1;
}

std::size_t H5Table::text(const std::string& name, const std::string& description) {
  Column c;
  c.is_text = true;
  c.dataset = create(group_, name, H5::StrType(H5::PredType::C_S1, H5T_VARIABLE), 1, block_);
  write_attribute(c.dataset, "description", description);
  columns_.push_back(std::move(c));
  return columns_.size() - 1;
}

void H5Table::end_row() {
  ++buffered_;
  if (buffered_ >= block_) flush();
}

void H5Table::flush() {
  if (buffered_ == 0) return;
  for (Column& c : columns_) {
    const std::size_t got = c.is_text ? c.strings.size() : c.numbers.size() / c.cols;
    if (got != buffered_ || (!c.is_text && c.numbers.size() != buffered_ * c.cols))
      throw std::logic_error("H5Table: a column did not get a value for every row");
    const int rank = c.cols == 1 ? 1 : 2;
    const hsize_t total[2] = {written_ + buffered_, c.cols}, start[2] = {written_, 0}, count[2] = {buffered_, c.cols};
    c.dataset.extend(total);
    H5::DataSpace file = c.dataset.getSpace();
    file.selectHyperslab(H5S_SELECT_SET, count, start);
    const H5::DataSpace memory(rank, count);
    if (c.is_text) {
      std::vector<const char*> p;
      p.reserve(c.strings.size());
      for (const auto& s : c.strings) p.push_back(s.c_str());
      c.dataset.write(p.data(), H5::StrType(H5::PredType::C_S1, H5T_VARIABLE), memory, file);
      c.strings.clear();
    } else {
      c.dataset.write(c.numbers.data(), H5::PredType::NATIVE_DOUBLE, memory, file);
      c.numbers.clear();
    }
  }
  written_ += buffered_;
  buffered_ = 0;
}

H5Table::~H5Table() {
  try {
    flush();
  } catch (...) {
    // flush() was not called: the error is lost, as a destructor cannot throw.
  }
}

}  // namespace fp::output
