#include "liosam/faults/fault.hpp"

#include <limits>
#include <stdexcept>

#include "liosam/faults/gps_faults.hpp"
#include "liosam/faults/imu_faults.hpp"
#include "liosam/faults/lidar_faults.hpp"

namespace liosam::faults {

Outcome unchanged(Record record) { return Outcome{{std::move(record)}, false}; }
Outcome changed(Record record) { return Outcome{{std::move(record)}, true}; }
Outcome dropped() { return Outcome{{}, true}; }

Window windowOf(const FaultSpec& spec, double bag_start, double at, double length) {
  const double begin = bag_start + spec.number("at", at);
  const double span = spec.number("length", length);
  return Window{begin, span < 0.0 ? std::numeric_limits<double>::infinity() : begin + span};
}

const std::vector<FaultType>& faultTypes() {
  static const std::vector<FaultType> types = {
      {"imu-gap", "at=5,length=0.5: no IMU samples in [at, at+length)", imuGap},
      {"imu-duplicate", "at=5,length=0.1: every IMU sample in the window recorded twice", imuDuplicate},
      {"imu-reverse", "at=5,length=0.1: IMU samples of the window arrive in reversed order", imuReverse},
      {"imu-delay", "at=5,length=0.1,delay=1.5: IMU samples of the window arrive delay s late", imuDelay},
      {"gyro-saturation", "limit=300: gyro clipped at +-limit deg/s", gyroSaturation},
      {"stamp-jump", "at=5,by=0.5,topic=all: stamps of topic (imu|lidar|gps|all) from at on are by s earlier", stampJump},
      {"drop-scans", "every=5: every n-th scan dropped", dropScans},
      {"lidar-outage", "at=5,length=3: no scans in the window", lidarOutage},
      {"empty-scan", "at=5,length=0.1: scans of the window have no points", emptyScan},
      {"nan-scan", "at=5,length=0.1: scans of the window are all NaN", nanScan},
      {"occlude", "at=5,length=0.1,keep=0.1: scans of the window keep only a keep fraction of azimuth", occludeScan},
      {"future-scan", "at=5,length=0.1,by=5: scans of the window stamped by s late", futureScan},
      {"lidar-offset", "by=0.02: every scan stamped by s late (lidar-IMU clock offset)", lidarClockOffset},
      {"gps-jump", "at=5,length=1,by=50: fixes of the window by m east", gpsJump},
      {"gps-nofix", "at=5,length=5: fixes of the window report NO_FIX", gpsNoFix},
      {"gps-zero-cov", "at=0,length=-1: fixes of the window report covariance 0 (length<0: to the end)", gpsZeroCovariance},
      {"gps-altitude", "by=30: every fix by m higher (another vertical datum)", gpsAltitudeOffset},
  };
  return types;
}

Fault makeFault(const std::string& text, double bag_start) {
  const FaultSpec spec = parseFaultSpec(text);
  for (const FaultType& type : faultTypes()) {
    if (type.name == spec.name) return type.make(spec, bag_start);
  }
  std::string known;
  for (const FaultType& type : faultTypes()) known += (known.empty() ? "" : ", ") + type.name;
  throw std::invalid_argument("unknown fault '" + spec.name + "'; known: " + known);
}

}  // namespace liosam::faults
