#pragma once
/// Streaming merge of results tables (/runs, /impacts) by run id, a column at a time: each
/// input's rows are in run order (checked as they are read), and so are the merged rows, an
/// input's rows of one run kept together in their recorded order. Memory is one block of rows
/// of a column and of the run ids per input, whatever the tables' lengths: 1 000 shards of a
/// 10^6-run campaign merge in the memory of a few (campaign_merge.cpp bounds the inputs open at
/// once).
#include <H5Cpp.h>

#include <cstddef>
#include <string>
#include <vector>

namespace fp::output {

/// Reads a 1-D or 2-D dataset of doubles, or a 1-D one of strings, a block of rows at a time
/// (without HDF5's chunk cache: a block is whole chunks of the tables this program writes).
class BlockReader {
 public:
  static constexpr std::size_t kBlockRows = 8192;  ///< H5Table's block: one chunk
  BlockReader(const H5::Group& group, const std::string& name);
  std::size_t rows() const { return rows_; }
  std::size_t cols() const { return cols_; }
  bool text() const { return text_; }
  /// The row's cols() values (valid until the next call).
  const double* numbers(std::size_t row);
  const std::string& string(std::size_t row);

 private:
  void load(std::size_t row);
  H5::DataSet dataset_;
  std::size_t rows_ = 0, cols_ = 1, first_ = 0, count_ = 0;
  bool text_ = false;
  std::vector<double> numbers_;
  std::vector<std::string> strings_;
};

struct TableInput {
  std::string label;  ///< names the input in messages (a file's path)
  H5::Group group;    ///< its table
};

/// Writes every column of the first input's table, gathered from all inputs in merged order,
/// into `out` (H5Table's layout: chunked, compressed, units and description kept);
/// `header_columns` (not a row per run) are copied from the first input. Throws
/// std::runtime_error naming the input that lacks a column, has other columns per row, or is
/// not in run order, and, with unique_runs, a run found in two inputs. Returns the row count.
std::size_t merge_tables(const std::vector<TableInput>& inputs, H5::Group& out, bool unique_runs,
                         const std::vector<std::string>& header_columns = {});

}  // namespace fp::output
