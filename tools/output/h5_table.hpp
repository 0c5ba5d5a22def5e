#pragma once
/// A table of appendable columns in an HDF5 group, written a block of rows at a time (chunked,
/// compressed, extendible datasets), so a table of any length is written in flat memory.
#include <H5Cpp.h>

#include <string>
#include <vector>

namespace fp::output {

class H5Table {
 public:
  explicit H5Table(H5::Group group, std::size_t block_rows = 8192);
  H5Table(const H5Table&) = delete;
  H5Table& operator=(const H5Table&) = delete;

  /// Declares a column of `cols` doubles per row (1: a 1-D dataset) or of strings; returns its index.
  std::size_t numeric(const std::string& name, std::size_t cols, const std::string& units, const std::string& description);
  std::size_t text(const std::string& name, const std::string& description);

  void put(std::size_t column, double v) { columns_[column].numbers.push_back(v); }
  void put(std::size_t column, const std::string& v) { columns_[column].strings.push_back(v); }
  /// Ends a row (every column must have received its values); writes a full block.
  void end_row();
  /// Writes what is buffered. Called by the destructor too, but call it to see errors.
  void flush();
  ~H5Table();

 private:
  struct Column {
    H5::DataSet dataset;
    std::size_t cols = 1;
    bool is_text = false;
    std::vector<double> numbers;
    std::vector<std::string> strings;
  };
  H5::Group group_;
  std::size_t block_, buffered_ = 0, written_ = 0;
  std::vector<Column> columns_;
};

}  // namespace fp::output
