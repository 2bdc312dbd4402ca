#pragma once
// A fault rewrites a recorded stream one message at a time. Each message carries the time it
// is recorded at (its arrival), which a fault may move away from the header stamp: a message
// recorded out of stamp order reaches the reader out of order, as from a real driver.
//
//   Fault f = makeFault("imu-gap:at=8,length=0.5", bag_start);
//   Outcome o = f(Record{message, message.stamp()});   // 0..n records out
#include <functional>
#include <string>
#include <vector>

#include "liosam/faults/fault_spec.hpp"
#include "liosam/io/sensor_message.hpp"

namespace liosam::faults {

struct Record {
  io::SensorMessage message;
  double record_time = 0.0;  // s, when the message is stored in the bag
};

/// What a fault made of one record; `affected` when it changed, dropped or added something.
struct Outcome {
  std::vector<Record> records;
  bool affected = false;
};
Outcome unchanged(Record record);
Outcome changed(Record record);
Outcome dropped();

using Fault = std::function<Outcome(Record)>;

/// One kind of fault: its name, its parameters with defaults, and how to build it from a spec
/// (times in the spec are relative to `bag_start`, the bag's first stamp).
struct FaultType {
  std::string name;
  std::string usage;  // parameters and what the fault does, one line
  std::function<Fault(const FaultSpec& spec, double bag_start)> make;
};

/// Every fault `liosam inject-fault` knows, in the order of the help text.
const std::vector<FaultType>& faultTypes();

/// Builds the fault named by `text` (NAME[:key=value,...]); throws std::invalid_argument naming
/// an unknown fault (listing the known ones) or a bad parameter.
Fault makeFault(const std::string& text, double bag_start);

/// Time window [begin, end) of a fault: `at` (default `at`) and `length` (default `length`)
/// seconds after bag_start; a negative length means "to the end of the bag".
struct Window {
  double begin = 0.0, end = 0.0;
  bool contains(double t) const { return t >= begin && t < end; }
};
Window windowOf(const FaultSpec& spec, double bag_start, double at, double length);

}  // namespace liosam::faults
