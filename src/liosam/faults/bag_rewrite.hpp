#pragma once
// Rewrites a bag with one fault injected: every topic of a supported type is read in header-
// stamp order (io::BagReader), passed through the fault and written (io::BagWriter) with the
// record time the fault gives it (the header stamp unless the fault moves it). Clouds with
// ring and time are written in the Velodyne layout, others as XYZI; IMU and GPS frame ids
// are the writer's defaults. Topics of other types are not copied.
#include <cstddef>
#include <string>

namespace liosam::faults {

struct RewriteCounts {
  std::size_t read = 0;      // messages read from the input
  std::size_t written = 0;   // messages written to the output
  std::size_t affected = 0;  // input messages the fault changed, dropped or multiplied
};

/// Throws io::BagError (input/output), std::invalid_argument (fault) with a one-line message.
RewriteCounts injectFault(const std::string& in_bag, const std::string& out_bag,
                          const std::string& fault);

}  // namespace liosam::faults
