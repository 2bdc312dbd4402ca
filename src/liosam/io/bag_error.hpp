#pragma once
#include <stdexcept>

namespace liosam::io {

/// Thrown for a bag that cannot be opened, read or written; the message names the file.
struct BagError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace liosam::io
