#include "output/h5_errors.hpp"

#include <H5Epublic.h>

namespace fp::output {
namespace {

std::uint64_t g_failures = 0;  // HDF5 is used by one thread (HDF5 1.10 is not thread-safe)
std::string g_last;

herr_t take_innermost(unsigned n, const H5E_error2_t* e, void* client) {
  auto* out = static_cast<std::string*>(client);
  if (n == 0 && e->desc) *out = e->desc;
  return 0;
}

herr_t count_failure(hid_t stack, void*) {
  ++g_failures;
  std::string innermost;
  H5Ewalk2(stack, H5E_WALK_UPWARD, take_innermost, &innermost);
  // A failed write names the file and the system's reason among many numbers: keep those two.
  const auto quoted = [&](const std::string& key) -> std::string {
    const auto at = innermost.find(key + " = '");
    if (at == std::string::npos) return {};
    const auto from = at + key.size() + 4, to = innermost.find('\'', from);
    return to == std::string::npos ? std::string() : innermost.substr(from, to - from);
  };
  const std::string file = quoted("filename"), reason = quoted("error message");
  g_last = reason.empty() ? innermost : (file.empty() ? "" : file + ": ") + reason;
  return 0;
}

}  // namespace

void quiet_hdf5() { H5Eset_auto2(H5E_DEFAULT, count_failure, nullptr); }

std::uint64_t hdf5_failures() { return g_failures; }

std::string last_hdf5_failure() { return g_last; }

}  // namespace fp::output
