#include "liosam/faults/bag_rewrite.hpp"

#include "liosam/faults/fault.hpp"
#include "liosam/io/bag_message.hpp"
#include "liosam/io/bag_reader.hpp"
#include "liosam/io/bag_writer.hpp"

namespace liosam::faults {
namespace {

void write(io::BagWriter& out, const Record& r) {
  const std::string& topic = r.message.topic;
  if (const auto* imu = std::get_if<ImuSample>(&r.message.data)) {
    out.writeImu(topic, *imu, "imu_link", r.record_time);
  } else if (const auto* scan = std::get_if<LidarScan>(&r.message.data)) {
    const bool full = scan->has_ring && scan->has_time;
    out.writeCloud(topic, *scan, full ? io::CloudLayout::Velodyne : io::CloudLayout::XYZI,
                   r.record_time);
  } else {
    const auto& fix = std::get<GpsFix>(r.message.data);
    if (fix.kind == GpsFix::Kind::Geodetic) {
      out.writeNavSatFix(topic, fix, "gps", r.record_time);
    } else {
      out.writeGpsOdometry(topic, fix, r.record_time);
    }
  }
}

}  // namespace

RewriteCounts injectFault(const std::string& in_bag, const std::string& out_bag,
                          const std::string& fault_text) {
  io::BagReader reader(in_bag);
  std::vector<std::string> topics;
  for (const io::TopicInfo& t : reader.topics())
    if (io::isSupportedType(t.type)) topics.push_back(t.name);
  reader.selectTopics(topics);
  Fault fault = makeFault(fault_text, reader.startTime());
  io::BagWriter writer(out_bag);
  RewriteCounts counts;
  while (auto message = reader.next()) {
    ++counts.read;
    const double stamp = message->stamp();
    Outcome outcome = fault(Record{std::move(*message), stamp});
    if (outcome.affected) ++counts.affected;
    for (const Record& r : outcome.records) {
      write(writer, r);
      ++counts.written;
    }
  }
  writer.close();
  return counts;
}

}  // namespace liosam::faults
