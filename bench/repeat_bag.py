#!/usr/bin/python3
"""Writes a bag that plays IN back to back LAPS times: lap k has every header stamp and
record time shifted by k * period, period = the bag's span plus one interval of its densest
topic (so the stream stays regular across the seam). For a scenario that starts and ends at
the same pose standing still (the simulated drive), the result is one long recording.
Every message must start with a std_msgs/Header (true of liosam simulate's bags).

  bench/repeat_bag.py IN OUT LAPS
"""
import struct
import sys

import genpy
import rosbag


def lap_period_ns(bag):
    info = bag.get_type_and_topic_info().topics
    densest = max(info, key=lambda t: info[t].message_count)
    stamps = [t.to_nsec() for _, _, t in bag.read_messages(topics=[densest])]
    gaps = sorted(b - a for a, b in zip(stamps, stamps[1:]))
    span = int(round((bag.get_end_time() - bag.get_start_time()) * 1e9))
    return span + gaps[len(gaps) // 2]


def shifted(raw, offset_ns):
    """The serialized message with its header stamp (bytes 4..11: secs, nsecs) moved."""
    datatype, data, md5sum, position, pytype = raw
    secs, nsecs = struct.unpack_from("<II", data, 4)
    stamp = secs * 1000000000 + nsecs + offset_ns
    data = bytearray(data)
    struct.pack_into("<II", data, 4, stamp // 1000000000, stamp % 1000000000)
    return (datatype, bytes(data), md5sum, position, pytype)


def main():
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    source, target, laps = sys.argv[1], sys.argv[2], int(sys.argv[3])
    with rosbag.Bag(source) as bag:
        period = lap_period_ns(bag)
        with rosbag.Bag(target, "w") as out:
            for lap in range(laps):
                offset = lap * period
                for topic, raw, t in bag.read_messages(raw=True):
                    when = genpy.Time(nsecs=t.to_nsec() + offset)
                    out.write(topic, shifted(raw, offset), when, raw=True)
    print(f"{target}: {laps} laps of {period / 1e9:.3f} s")


if __name__ == "__main__":
    main()
