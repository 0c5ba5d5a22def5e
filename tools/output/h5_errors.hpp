#pragma once
/// HDF5 reports failures on its error stack, and some only when a file or dataset is closed (a
/// full disk is seen when the cache is flushed, often in a destructor, where nothing is thrown).
/// This project prints none of HDF5's stacks: it counts the failures, keeps the message of the
/// latest, and the writers refuse to rename an output made while any write failed.
#include <cstdint>
#include <string>

namespace fp::output {

/// Installs the counting handler in place of HDF5's printing one (call before any HDF5 use;
/// it replaces H5::Exception::dontPrint, which would remove the count).
void quiet_hdf5();
/// HDF5 API calls that failed since the program started.
std::uint64_t hdf5_failures();
/// The innermost description of the latest failure, with the system's reason when HDF5 names
/// one (e.g. "... error message = 'No space left on device'").
std::string last_hdf5_failure();

}  // namespace fp::output
