#include "liosam/io/bag_reader.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <map>
#include <optional>
#include <utility>

#include <fmt/format.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <spdlog/spdlog.h>

#include "liosam/io/bag_file.hpp"
#include "liosam/io/bag_message.hpp"
#include "liosam/io/reorder_buffer.hpp"

namespace liosam::io {
namespace {

constexpr std::size_t kWarningsPerTopic = 5;  // then counted silently

std::string withoutSlash(const std::string& topic) {
  return !topic.empty() && topic.front() == '/' ? topic.substr(1) : topic;
}

double seconds(const ros::Time& t) { return t.toSec(); }

// Per-topic state of the stream.
struct TopicState {
  std::string requested_name;
  std::optional<double> last_stamp;    // of the message stored just before
  std::optional<double> newest_stamp;  // of the messages delivered
  // stamp - record time of the message stored just before, and of the newest delivered one
  std::optional<double> previous_offset, newest_offset;
  std::optional<SensorMessage> suspect;  // far behind the newest: late, or a clock step?
  double suspect_offset = 0.0;
  bool stepped_back = false;             // skipping until the stamps catch up
  std::size_t warnings = 0;
};

}  // namespace

struct BagReader::Impl {
  std::string path;
  ReaderOptions options;
  rosbag::Bag bag;
  double start = 0.0, end = 0.0, current = 0.0;
  std::unique_ptr<rosbag::View> view;
  rosbag::View::iterator it;
  std::map<std::string, TopicState> selected;  // by bag topic name
  ReorderBuffer buffer{1.0, 0};
  std::optional<double> last_delivered;
  ReadStats stats;

  std::string where(const std::string& topic, double t) const {
    return fmt::format("bag '{}', topic '{}', t={:.6f}", path, topic, t);
  }

  void warn(TopicState& state, const std::string& text) {
    if (state.warnings < kWarningsPerTopic) {
      spdlog::warn("{}{}", text,
                   ++state.warnings == kWarningsPerTopic ? " (further ones only counted)" : "");
    }
  }

  void readOne();
  /// Whether a message whose stamp - record time is `offset` jumped ahead (records it).
  bool stampedAhead(TopicState& state, double offset) const;
  void skipRewound(TopicState& state, const std::string& topic, double stamp);
  void accept(TopicState& state, SensorMessage message, double offset);
  SensorMessage deliver(SensorMessage message);
};

void BagReader::Impl::readOne() {
  const rosbag::MessageInstance& m = *it;
  const std::string& topic = m.getTopic();
  const double record = seconds(m.getTime());
  current = record;
  TopicState& state = selected.at(topic);
  BagMessage decoded;
  try {
    decoded = decodeBagMessage(m, options.unknown_gps_variance);
  } catch (const BagError& e) {
    throw BagError("bag '" + path + "', " + e.what());
  } catch (const std::exception& e) {  // rosbag / deserialization on a corrupt record
    throw BagError(where(topic, record) + ": bag is truncated or corrupt: " + e.what());
  }
  stats.cloud_points_in += decoded.cloud.points_in;
  stats.cloud_points_dropped += decoded.cloud.dropped_nonfinite;
  stats.cloud_invalid_ring += decoded.cloud.invalid_ring;
  if (!decoded.data) {
    const std::string what = "bag '" + path + "': " + decoded.problem;
    if (!options.skip_bad_messages) throw BagError(what);
    ++stats.skipped_bad;
    warn(state, what + " - skipped");
    return;
  }
  SensorMessage message{state.requested_name, std::move(*decoded.data)};
  if (message.stamp() == 0.0) {
    ++stats.zero_stamps;
    message.setStamp(record);
    warn(state, where(topic, record) + ": header stamp is 0, using the record time");
  }
  const double stamp = message.stamp();
  if (stampedAhead(state, stamp - record)) {
    ++stats.stamped_ahead;
    ++stats.skipped_bad;
    warn(state, fmt::format("{}: header stamp {:.6f} jumped ahead of the topic's arrival times "
                            "(a stamp in the future) - skipped", where(topic, record), stamp));
    return;
  }
  const std::optional<double> previous = std::exchange(state.last_stamp, stamp);
  if (previous && stamp < *previous) {
    ++stats.backwards_stamps;
    warn(state, fmt::format("{}: header stamp {:.6f} goes back {:.6f} s", where(topic, record),
                            stamp, *previous - stamp));
  }
  const bool behind = state.newest_stamp && stamp < *state.newest_stamp - options.max_rewind;
  if (state.suspect) {
    SensorMessage suspect = std::move(*state.suspect);
    state.suspect.reset();
    if (!behind) {
      accept(state, std::move(suspect), state.suspect_offset);  // it was only late
    } else {
      skipRewound(state, topic, suspect.stamp());
      state.stepped_back = true;
    }
  }
  if (state.stepped_back && stamp <= *state.newest_stamp) {  // not yet caught up
    skipRewound(state, topic, stamp);
    return;
  }
  if (behind) {
    state.suspect = std::move(message);
    state.suspect_offset = stamp - record;
    return;
  }
  state.stepped_back = false;
  accept(state, std::move(message), stamp - record);
}

bool BagReader::Impl::stampedAhead(TopicState& state, double offset) const {
  const std::optional<double> previous = std::exchange(state.previous_offset, offset);
  if (!previous || !state.newest_offset) return false;
  return offset - std::max(*previous, *state.newest_offset) > options.max_ahead;
}

void BagReader::Impl::skipRewound(TopicState& state, const std::string& topic, double stamp) {
  ++stats.rewound;
  ++stats.skipped_bad;
  warn(state, fmt::format("{}: header stamp is {:.3f} s behind the topic's newest (clock stepped "
                          "back) - skipped until the stamps catch up",
                          where(topic, stamp), *state.newest_stamp - stamp));
}

void BagReader::Impl::accept(TopicState& state, SensorMessage message, double offset) {
  const double stamp = message.stamp();
  if (!state.newest_stamp || stamp >= *state.newest_stamp) {
    state.newest_stamp = stamp;
    state.newest_offset = offset;
  }
  buffer.push(std::move(message));
}

SensorMessage BagReader::Impl::deliver(SensorMessage message) {
  const double stamp = message.stamp();
  if (last_delivered && stamp < *last_delivered) ++stats.late;
  last_delivered = last_delivered ? std::max(*last_delivered, stamp) : stamp;
  switch (message.data.index()) {
    case 0: ++stats.imu; break;
    case 1: ++stats.clouds; break;
    default: ++stats.gps; break;
  }
  return message;
}

BagReader::BagReader(const std::string& path, ReaderOptions options)
    : impl_(std::make_unique<Impl>()) {
  impl_->path = path;
  impl_->options = options;
  openBagForReading(impl_->bag, path);
  try {
    rosbag::View all(impl_->bag);
    if (all.size() > 0) {
      impl_->start = seconds(all.getBeginTime());
      impl_->end = seconds(all.getEndTime());
    }
  } catch (const std::exception& e) {
    throw BagError("bag '" + path + "' is truncated or corrupt: " + e.what());
  }
  impl_->current = impl_->start;
}

BagReader::~BagReader() = default;

const std::string& BagReader::path() const { return impl_->path; }
double BagReader::startTime() const { return impl_->start; }
double BagReader::endTime() const { return impl_->end; }
double BagReader::currentTime() const { return impl_->current; }
const ReadStats& BagReader::stats() const { return impl_->stats; }

std::vector<TopicInfo> BagReader::topics() const {
  std::map<std::string, TopicInfo> by_name;
  rosbag::View all(impl_->bag);
  for (const rosbag::ConnectionInfo* c : all.getConnections()) {
    TopicInfo& info = by_name[c->topic];
    info.name = c->topic;
    if (info.type.empty()) {
      info.type = c->datatype;
    } else if (info.type.find(c->datatype) == std::string::npos) {
      info.type += "|" + c->datatype;  // one topic recorded with several types
    }
  }
  for (auto& [name, info] : by_name) {
    rosbag::View one(impl_->bag, rosbag::TopicQuery(name));
    info.count = one.size();
    if (info.count > 0) {
      info.first_time = seconds(one.getBeginTime());
      info.last_time = seconds(one.getEndTime());
    }
  }
  std::vector<TopicInfo> out;
  for (auto& [name, info] : by_name) out.push_back(std::move(info));
  return out;
}

bool BagReader::hasTopic(const std::string& topic) const {
  const std::vector<TopicInfo> available = topics();
  return std::any_of(available.begin(), available.end(),
                     [&](const TopicInfo& t) { return withoutSlash(t.name) == withoutSlash(topic); });
}

void BagReader::selectTopics(const std::vector<std::string>& requested) {
  const std::vector<TopicInfo> available = topics();
  std::string listing;
  for (const TopicInfo& t : available) {
    listing += (listing.empty() ? "" : ", ") + t.name + " (" + t.type + ")";
  }
  if (listing.empty()) listing = "none";
  std::map<std::string, TopicState> selected;
  for (const std::string& wanted : requested) {
    const auto match = std::find_if(available.begin(), available.end(), [&](const TopicInfo& t) {
      return withoutSlash(t.name) == withoutSlash(wanted);
    });
    if (match == available.end()) {
      throw BagError("bag '" + impl_->path + "' has no topic '" + wanted + "'; it has: " + listing);
    }
    if (!isSupportedType(match->type)) {
      throw BagError("bag '" + impl_->path + "', topic '" + match->name + "' is " + match->type +
                     "; supported: " + supportedTypes());
    }
    TopicState state;
    state.requested_name = wanted;
    selected.emplace(match->name, std::move(state));
  }
  std::vector<std::string> names;
  for (const auto& [name, state] : selected) names.push_back(name);
  impl_->selected = std::move(selected);
  impl_->view = std::make_unique<rosbag::View>(impl_->bag, rosbag::TopicQuery(names));
  impl_->it = impl_->view->begin();
  impl_->buffer = ReorderBuffer(impl_->options.reorder_window, impl_->options.reorder_max_bytes);
  impl_->last_delivered.reset();
  impl_->stats = ReadStats{};
  impl_->current = impl_->start;
}

std::optional<SensorMessage> BagReader::next() {
  Impl& d = *impl_;
  if (!d.view) throw BagError("bag '" + d.path + "': next() called before selectTopics()");
  while (true) {
    if (auto ready = d.buffer.popReady()) return d.deliver(std::move(*ready));
    if (d.it == d.view->end()) {
      for (auto& [name, state] : d.selected) {  // a message late at the very end
        if (state.suspect) {
          d.accept(state, std::move(*std::exchange(state.suspect, std::nullopt)), state.suspect_offset);
        }
      }
      if (auto ready = d.buffer.popReady()) return d.deliver(std::move(*ready));
      break;
    }
    d.readOne();
    try {
      ++d.it;
    } catch (const std::exception& e) {
      throw BagError("bag '" + d.path + "' is truncated or corrupt after t=" +
                     fmt::format("{:.6f}", d.current) + ": " + e.what());
    }
  }
  if (auto rest = d.buffer.popOldest()) return d.deliver(std::move(*rest));
  return std::nullopt;
}

}  // namespace liosam::io
