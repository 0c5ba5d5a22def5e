#include "cli/safe_output.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "output/h5_errors.hpp"

namespace fp::cli {

void check_output(const std::string& path, const std::vector<std::string>& inputs) {
  struct stat out {};
  if (::stat(path.c_str(), &out) != 0) return;  // a new file (stat follows links)
  if (!S_ISREG(out.st_mode)) throw std::runtime_error(path + ": the output exists and is not a regular file; refusing to replace it");
  for (const std::string& in : inputs) {
    struct stat s {};
    if (!in.empty() && ::stat(in.c_str(), &s) == 0 && s.st_dev == out.st_dev && s.st_ino == out.st_ino)
      throw std::runtime_error(path + ": the output is the input " + in + "; choose another output path");
  }
}

SafeOutput::SafeOutput(std::string path, const std::vector<std::string>& inputs) : path_(std::move(path)) {
  check_output(path_, inputs);
  temporary_ = path_ + ".partial-" + std::to_string(::getpid());
  hdf5_failures_ = output::hdf5_failures();
}

SafeOutput::~SafeOutput() {
  if (!committed_) std::remove(temporary_.c_str());
}

void SafeOutput::commit() {
  commit_file(temporary_, path_, hdf5_failures_);
  committed_ = true;
}

void commit_file(const std::string& temporary, const std::string& path, std::uint64_t hdf5_failures_before) {
  const auto fail = [&](const std::string& why) {
    std::remove(temporary.c_str());
    throw std::runtime_error(path + ": cannot write the output (" + why + "); nothing was written under that name");
  };
  if (output::hdf5_failures() > hdf5_failures_before) fail("HDF5: " + output::last_hdf5_failure());
  // Durable before it is visible under its name: a crash after the rename leaves the whole file.
  const int fd = ::open(temporary.c_str(), O_RDONLY);
  if (fd < 0) fail(std::strerror(errno));
  const bool synced = ::fsync(fd) == 0;
  const int err = errno;
  ::close(fd);
  if (!synced) fail(std::strerror(err));
  std::error_code ec;
  std::filesystem::rename(temporary, path, ec);
  if (ec) fail(ec.message());
}

}  // namespace fp::cli
