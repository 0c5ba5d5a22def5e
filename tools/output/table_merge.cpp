#include "output/table_merge.hpp"

#include <algorithm>
#include <queue>
#include <stdexcept>

#include "output/h5_helpers.hpp"
#include "output/h5_table.hpp"

namespace fp::output {

BlockReader::BlockReader(const H5::Group& group, const std::string& name) {
  H5::DSetAccPropList access;
  access.setChunkCache(H5D_CHUNK_CACHE_NSLOTS_DEFAULT, 0, H5D_CHUNK_CACHE_W0_DEFAULT);
  dataset_ = group.openDataSet(name, access);
  const H5::DataSpace space = dataset_.getSpace();
  const int rank = space.getSimpleExtentNdims();
  text_ = dataset_.getTypeClass() == H5T_STRING;
  if (rank < 1 || rank > 2 || (text_ && rank != 1))
    throw std::runtime_error(group.getObjName() + "/" + name + ": expected a 1-D or 2-D table column");
  hsize_t dims[2] = {0, 1};
  space.getSimpleExtentDims(dims);
  rows_ = dims[0];
  cols_ = rank == 2 ? dims[1] : 1;
  if (cols_ == 0 || cols_ > 4096)
    throw std::runtime_error(group.getObjName() + "/" + name + ": " + std::to_string(cols_) + " columns is not a table of this program");
}

void BlockReader::load(std::size_t row) {
  if (row >= first_ && row < first_ + count_) return;
  if (row >= rows_) throw std::out_of_range("BlockReader: row past the table");
  first_ = row - row % kBlockRows;
  count_ = std::min(kBlockRows, rows_ - first_);
  const int rank = cols_ == 1 ? 1 : 2;
  const hsize_t start[2] = {first_, 0}, count[2] = {count_, cols_};
  H5::DataSpace file = dataset_.getSpace();
  file.selectHyperslab(H5S_SELECT_SET, count, start);
  const H5::DataSpace memory(rank, count);
  if (text_) {
    const H5::StrType type(H5::PredType::C_S1, H5T_VARIABLE);
    std::vector<char*> p(count_, nullptr);
    dataset_.read(p.data(), type, memory, file);
    strings_.clear();
    for (char* c : p) strings_.emplace_back(c ? c : "");
    H5::DataSet::vlenReclaim(p.data(), type, memory);
  } else {
    numbers_.resize(count_ * cols_);
    dataset_.read(numbers_.data(), H5::PredType::NATIVE_DOUBLE, memory, file);
  }
}

const double* BlockReader::numbers(std::size_t row) {
  load(row);
  return &numbers_[(row - first_) * cols_];
}

const std::string& BlockReader::string(std::size_t row) {
  load(row);
  return strings_[row - first_];
}

namespace {

std::vector<std::string> members(const H5::Group& g) {
  std::vector<std::string> out;
  for (hsize_t i = 0; i < g.getNumObjs(); ++i) out.push_back(g.getObjnameByIdx(i));
  return out;
}

/// The next row of each input in merged order: smallest run id first, the earlier input on a tie
/// (a run's rows come from one input, so ties are rows of one run).
class Merger {
 public:
  Merger(const std::vector<TableInput>& inputs, bool unique_runs) : inputs_(inputs), unique_(unique_runs) {
    for (std::size_t i = 0; i < inputs.size(); ++i) {
      ids_.emplace_back(inputs[i].group, "run");
      if (ids_.back().text() || ids_.back().cols() != 1)
        throw std::runtime_error(inputs[i].label + ": its run column is not one number a row");
      next_.push_back(0);
      previous_.push_back(-1.0);
      push(i);
    }
  }
  bool done() const { return heap_.empty(); }
  /// Rows of input i's table (its run column).
  std::size_t rows(std::size_t i) const { return ids_[i].rows(); }
  /// (input, row) of the next merged row.
  std::pair<std::size_t, std::size_t> pop() {
    const Entry e = heap_.top();
    heap_.pop();
    if (unique_ && e.id == last_id_ && emitted_ && e.input != last_input_)
      throw std::runtime_error("run " + std::to_string(static_cast<long long>(e.id)) + " is in both " +
                               inputs_[last_input_].label + " and " + inputs_[e.input].label);
    emitted_ = true;
    last_id_ = e.id;
    last_input_ = e.input;
    const std::size_t row = next_[e.input]++;
    push(e.input);
    return {e.input, row};
  }

 private:
  struct Entry {
    double id;
    std::size_t input;
    bool operator>(const Entry& o) const { return id != o.id ? id > o.id : input > o.input; }
  };
  void push(std::size_t i) {
    const std::size_t row = next_[i];
    if (row >= ids_[i].rows()) return;
    const double id = *ids_[i].numbers(row);
    if (!(id >= previous_[i]))
      throw std::runtime_error(inputs_[i].label + ": " + inputs_[i].group.getObjName() + " is not in run order at row " +
                               std::to_string(row));
    previous_[i] = id;
    heap_.push({id, i});
  }
  const std::vector<TableInput>& inputs_;
  bool unique_;
  std::vector<BlockReader> ids_;
  std::vector<std::size_t> next_;
  std::vector<double> previous_;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> heap_;
  bool emitted_ = false;
  double last_id_ = 0;
  std::size_t last_input_ = 0;
};

}  // namespace

std::size_t merge_tables(const std::vector<TableInput>& inputs, H5::Group& out, bool unique_runs,
                         const std::vector<std::string>& header_columns) {
  if (inputs.empty()) throw std::runtime_error("merge: no tables to merge");
  std::size_t total = 0;
  for (const std::string& name : members(inputs[0].group)) {
    if (std::find(header_columns.begin(), header_columns.end(), name) != header_columns.end()) {
      if (H5Ocopy(inputs[0].group.getId(), name.c_str(), out.getId(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT) < 0)
        throw std::runtime_error("merge: cannot copy " + name);
      continue;
    }
    std::vector<BlockReader> columns;
    for (const TableInput& in : inputs) {
      if (!in.group.nameExists(name))
        throw std::runtime_error(in.label + " lacks " + in.group.getObjName() + "/" + name + ", which " + inputs[0].label + " has");
      columns.emplace_back(in.group, name);
      if (columns.back().text() != columns[0].text() || columns.back().cols() != columns[0].cols())
        throw std::runtime_error(in.label + ": " + in.group.getObjName() + "/" + name + " has other columns than in " + inputs[0].label);
    }
    // The run ids decide the order; every column is merged in that order (unique runs checked once).
    Merger merger(inputs, unique_runs && name == "run");
    for (std::size_t i = 0; i < inputs.size(); ++i)
      if (columns[i].rows() != merger.rows(i))
        throw std::runtime_error(inputs[i].label + ": " + inputs[i].group.getObjName() + "/" + name + " has " +
                                 std::to_string(columns[i].rows()) + " rows, its run column " + std::to_string(merger.rows(i)));
    const H5::DataSet first = inputs[0].group.openDataSet(name);
    const std::string description = read_string_attribute(first, "description");
    H5Table table(out);
    const bool text = columns[0].text();
    const std::size_t cols = columns[0].cols();
    const std::size_t c = text ? table.text(name, description)
                               : table.numeric(name, cols, read_string_attribute(first, "units"), description);
    std::size_t rows = 0;
    while (!merger.done()) {
      const auto [i, row] = merger.pop();
      if (text) {
        table.put(c, columns[i].string(row));
      } else {
        const double* v = columns[i].numbers(row);
        for (std::size_t k = 0; k < cols; ++k) table.put(c, v[k]);
      }
      table.end_row();
      ++rows;
    }
    table.flush();
    total = rows;
  }
  return total;
}

}  // namespace fp::output
