#pragma once
/// Outputs that never destroy an input: an output path is refused when it names one of the
/// command's inputs (the same file: device and inode, after links, so `dir/./f.h5` and a
/// symbolic link are caught) or an existing non-regular file (a device, a FIFO, a directory);
/// the output is written under a temporary name beside it and renamed over the path only when
/// complete, so a failed or interrupted command leaves the old file as it was.
#include <cstdint>
#include <string>
#include <vector>

namespace fp::cli {

class SafeOutput {
 public:
  /// Throws std::runtime_error naming the path and the input it would overwrite.
  SafeOutput(std::string path, const std::vector<std::string>& inputs);
  ~SafeOutput();  ///< removes the temporary file unless committed
  SafeOutput(const SafeOutput&) = delete;
  SafeOutput& operator=(const SafeOutput&) = delete;
  /// Where to write.
  const std::string& temporary() const { return temporary_; }
  /// Syncs the temporary file and renames it over the path; throws (the temporary removed) if
  /// an HDF5 call failed while the output was being written (a full disk is seen by HDF5 when
  /// it flushes, often where it cannot throw: h5_errors.hpp).
  void commit();

 private:
  std::string path_, temporary_;
  std::uint64_t hdf5_failures_ = 0;
  bool committed_ = false;
};

/// The checks of SafeOutput alone, for an output written by other means (e.g. a journal).
void check_output(const std::string& path, const std::vector<std::string>& inputs);

/// Renames a finished temporary file over `path` as SafeOutput::commit does, if no HDF5 call
/// failed after the count `hdf5_failures_before`; otherwise removes it and throws.
void commit_file(const std::string& temporary, const std::string& path, std::uint64_t hdf5_failures_before);

}  // namespace fp::cli
