#!/usr/bin/python3
"""Helpers for node_test.sh, talking to a ROS master with Debian's rospy.

  node_probe.py wait-master TIMEOUT
  node_probe.py wait-subscribed NODE TIMEOUT TOPIC...       NODE subscribes every TOPIC
  node_probe.py record OUT.json READY_FILE                   count the node's outputs until SIGINT
  node_probe.py rviz-topics RVIZ_FILE                        every topic RViz shows is advertised
  node_probe.py save-map NODE FOLDER RESOLUTION              call lio_sam/save_map into FOLDER
  node_probe.py bag-stats BAG GPS_TOPIC OUT.json             IMU stamps, scan and GPS counts
  node_probe.py check PROBE.json SUMMARY.json BAG_STATS.json IMU_RATE MAX_DROPS
  node_probe.py check-graph PROBE.json SUMMARY.json OFFLINE_SUMMARY.json
                                                             GPS and loop factors as offline, loop markers
"""
import json
import os
import signal
import sys
import time
import xmlrpc.client


def master():
    return xmlrpc.client.ServerProxy(os.environ["ROS_MASTER_URI"])


def wait_master(timeout):
    deadline = time.time() + float(timeout)
    while time.time() < deadline:
        try:
            code, _, _ = master().getPid("/node_probe")
            if code == 1:
                return 0
        except OSError:
            pass
        time.sleep(0.1)
    print("no ROS master at", os.environ["ROS_MASTER_URI"])
    return 1


def wait_subscribed(node, timeout, topics):
    deadline = time.time() + float(timeout)
    wanted = {t if t.startswith("/") else "/" + t for t in topics}
    while time.time() < deadline:
        _, _, state = master().getSystemState("/node_probe")
        subscribed = {topic for topic, nodes in state[1] if node in nodes}
        if wanted <= subscribed:
            return 0
        time.sleep(0.1)
    print(node, "did not subscribe", sorted(wanted), "within", timeout, "s")
    return 1


def record(out_path, ready_file):
    import rospy
    from nav_msgs.msg import Odometry, Path
    from sensor_msgs.msg import PointCloud2
    from std_msgs.msg import Float64
    from tf2_msgs.msg import TFMessage

    rospy.init_node("node_probe", anonymous=True, disable_signals=True)
    data = {"imu_odometry_stamps": [], "mapping_stamps": [], "lag": [], "latency": [],
            "path_lengths": [], "clouds": {}, "tf": {}, "tf_static": [], "loop_segments": []}
    marker_array = []  # the MarkerArray class, built from the publisher's definition

    def count_loops(msg):
        # No Python visualization_msgs package needed: the class comes from the definition the
        # publisher sends in its connection header, as rostopic does for unknown types.
        if not marker_array:
            import genpy.dynamic
            header = msg._connection_header
            marker_array.append(genpy.dynamic.generate_dynamic(header["type"], header["message_definition"])[header["type"]])
        markers = marker_array[0]().deserialize(msg._buff).markers
        edges = [m for m in markers if m.ns == "loop_edges"]
        data["loop_segments"].append(len(edges[0].points) // 2 if edges else -1)

    def count_tf(msg):
        for t in msg.transforms:
            key = t.header.frame_id + "->" + t.child_frame_id
            data["tf"][key] = data["tf"].get(key, 0) + 1

    def keep_static(msg):
        data["tf_static"] += [t.header.frame_id + "->" + t.child_frame_id for t in msg.transforms]

    def cloud_counter(name):
        data["clouds"][name] = 0

        def count(msg):
            data["clouds"][name] += 1
        return count

    subs = [
        rospy.Subscriber("odometry/imu", Odometry,
                         lambda m: data["imu_odometry_stamps"].append(m.header.stamp.to_sec()),
                         queue_size=100000, tcp_nodelay=True),
        rospy.Subscriber("lio_sam/mapping/odometry", Odometry,
                         lambda m: data["mapping_stamps"].append(m.header.stamp.to_sec()),
                         queue_size=10000, tcp_nodelay=True),
        rospy.Subscriber("lio_sam/mapping/lag", Float64, lambda m: data["lag"].append(m.data), queue_size=10000),
        rospy.Subscriber("lio_sam/mapping/latency", Float64, lambda m: data["latency"].append(m.data),
                         queue_size=10000),
        rospy.Subscriber("lio_sam/mapping/path", Path, lambda m: data["path_lengths"].append(len(m.poses)),
                         queue_size=100),
        rospy.Subscriber("/tf", TFMessage, count_tf, queue_size=100000, tcp_nodelay=True),
        rospy.Subscriber("/tf_static", TFMessage, keep_static, queue_size=10),
    ]
    subs.append(rospy.Subscriber("lio_sam/mapping/loop_closure_constraints", rospy.AnyMsg, count_loops, queue_size=100))
    for name in ("cloud_registered", "map_local", "map_global"):
        subs.append(rospy.Subscriber("lio_sam/mapping/" + name, PointCloud2, cloud_counter(name), queue_size=10))

    stop = []
    signal.signal(signal.SIGINT, lambda *_: stop.append(1))
    signal.signal(signal.SIGTERM, lambda *_: stop.append(1))
    while not stop and not all(s.get_num_connections() > 0 for s in subs):
        time.sleep(0.05)
    open(ready_file, "w").close()
    while not stop:
        time.sleep(0.05)
    with open(out_path, "w") as f:
        json.dump(data, f)
    rospy.signal_shutdown("done")
    return 0


def rviz_topics(rviz_file):
    import yaml
    with open(rviz_file) as f:
        config = yaml.safe_load(f)
    shown = [d["Topic"] for d in config["Visualization Manager"]["Displays"] if "Topic" in d]
    _, _, published = master().getPublishedTopics("/node_probe", "")
    advertised = {name for name, _ in published}
    missing = [t for t in shown if "/" + t.lstrip("/") not in advertised]
    if missing:
        print("RViz shows topics nobody advertises:", missing, "advertised:", sorted(advertised))
        return 1
    print("rviz.rviz: all", len(shown), "topics are advertised")
    return 0


def save_map(node, folder, resolution):
    import rospy
    from std_srvs.srv import Trigger
    rospy.set_param(node + "/save_map_directory", folder)
    rospy.set_param(node + "/save_map_resolution", float(resolution))
    rospy.wait_for_service("lio_sam/save_map", timeout=10)
    response = rospy.ServiceProxy("lio_sam/save_map", Trigger)()
    print("save_map:", response.success, response.message)
    return 0 if response.success else 1


def bag_stats(bag_path, gps_topic, out_path):
    import rosbag
    imu_stamps, scans, gps = [], 0, 0
    gps_topic = gps_topic.lstrip("/")
    with rosbag.Bag(bag_path) as bag:
        topics = [t for name in ("imu_raw", "points_raw", gps_topic) for t in (name, "/" + name)]
        for topic, msg, _ in bag.read_messages(topics=topics):
            if topic.lstrip("/") == "imu_raw":
                imu_stamps.append(msg.header.stamp.to_sec())
            elif topic.lstrip("/") == gps_topic:
                gps += 1
            else:
                scans += 1
    with open(out_path, "w") as f:
        json.dump({"imu": len(imu_stamps), "scans": scans, "gps": gps, "imu_stamps": imu_stamps}, f)
    print("bag: %d IMU samples, %d scans, %d GPS fixes on '%s'" % (len(imu_stamps), scans, gps, gps_topic))
    return 0


def check(probe_path, summary_path, bag_stats_path, imu_rate, max_drops):
    probe = json.load(open(probe_path))
    summary = json.load(open(summary_path))
    bag = json.load(open(bag_stats_path))
    failures = []
    imu = probe["imu_odometry_stamps"]
    mapping = probe["mapping_stamps"]
    if len(imu) < 2 or not mapping:
        print("FAIL: no odometry received (imu %d, mapping %d)" % (len(imu), len(mapping)))
        return 1
    # IMU-rate odometry: from the first estimated state on, one message per IMU sample.
    expected = [t for t in bag["imu_stamps"] if t >= imu[0]]
    rate = (len(imu) - 1) / (imu[-1] - imu[0])
    print("odometry/imu: %d messages, %.1f Hz in stamp time (IMU %g Hz), %d IMU samples from the first one on;"
          " first %.2f s after the first scan's odometry" % (len(imu), rate, float(imu_rate), len(expected), imu[0] - mapping[0]))
    if abs(rate - float(imu_rate)) > 0.02 * float(imu_rate):
        failures.append("odometry/imu rate %.1f Hz" % rate)
    if len(imu) != len(expected) or summary["imu_odometry_published"] != len(imu):
        failures.append("odometry/imu: %d received, %d published, %d IMU samples"
                        % (len(imu), summary["imu_odometry_published"], len(expected)))
    if summary["imu_received"] != bag["imu"]:
        failures.append("node received %d IMU samples, bag has %d" % (summary["imu_received"], bag["imu"]))
    # GPS is never dropped either: every fix reaches the graph.
    graph_gps = summary["graph"]["gps"]
    print("gps: bag %d, received %d, unusable %d, late %d; graph received %d, factors added %d, rejected %d"
          % (bag["gps"], summary["gps_received"], summary["gps_unusable"], summary["gps_late"],
             graph_gps["received"], graph_gps["added"], graph_gps["rejected"]))
    if summary["gps_received"] != bag["gps"] or graph_gps["received"] != bag["gps"] or summary["gps_unusable"]:
        failures.append("GPS: bag %d, node received %d (%d unusable), graph received %d"
                        % (bag["gps"], summary["gps_received"], summary["gps_unusable"], graph_gps["received"]))
    # Mapping odometry: one per processed scan; every scan either processed, dropped or
    # waiting for the IMU to initialize.
    processed, dropped = summary["scans_processed"], summary["scans_dropped"]
    waiting = summary["odometry"]["waiting_for_imu"] + summary["scans_out_of_order"]
    print("scans: bag %d, received %d, processed %d, dropped %d, before initialization or out of order %d;"
          " mapping odometry %d" % (bag["scans"], summary["scans_received"], processed, dropped, waiting, len(mapping)))
    if summary["scans_received"] != bag["scans"]:
        failures.append("node received %d of %d scans" % (summary["scans_received"], bag["scans"]))
    if len(mapping) != processed:
        failures.append("%d mapping odometry messages for %d processed scans" % (len(mapping), processed))
    if processed + dropped + waiting != summary["scans_received"]:
        failures.append("scan accounting: %d + %d + %d != %d" % (processed, dropped, waiting, summary["scans_received"]))
    if dropped > int(max_drops):
        failures.append("%d scans dropped (allowed %s)" % (dropped, max_drops))
    if mapping != sorted(mapping):
        failures.append("mapping odometry out of order")
    lat = summary["latency_seconds"]
    print("latency arrival->odometry: mean %.3f s, p95 %.3f s, max %.3f s; lag (ROS now - stamp) mean %.3f s"
          % (lat["mean"], lat["p95"], lat["max"], summary["lag_seconds"]["mean"]))
    total = summary["timings"]["ms_per_scan"]["total"]
    print("estimator ms per scan: %s; clouds received: %s, paths: %d"
          % (", ".join("%s %.1f" % (k, v) for k, v in sorted(total.items())), probe["clouds"], len(probe["path_lengths"])))
    if not probe["path_lengths"] or probe["path_lengths"][-1] != summary["odometry"]["keyframes"]:
        failures.append("last path has %s poses for %d keyframes"
                        % (probe["path_lengths"][-1:] or "no", summary["odometry"]["keyframes"]))
    if probe["clouds"].get("cloud_registered", 0) == 0:
        failures.append("no registered cloud")
    # TF as LIO-SAM's: odom -> base_link with every IMU odometry, map -> odom and the lidar
    # mounting static (frames from params.yaml's defaults).
    print("tf:", probe["tf"], "static:", probe["tf_static"])
    if probe["tf"].get("odom->base_link", 0) != len(imu):
        failures.append("odom->base_link %d times for %d IMU odometry messages" % (probe["tf"].get("odom->base_link", 0), len(imu)))
    for frames in ("map->odom", "base_link->lidar_link"):
        if frames not in probe["tf_static"]:
            failures.append("static transform %s missing" % frames)
    for f in failures:
        print("FAIL:", f)
    return 1 if failures else 0


def check_graph(probe_path, summary_path, offline_summary_path):
    """The node's graph as the offline run's (GPS and loop factors), and its loops drawn."""
    probe = json.load(open(probe_path))
    node = json.load(open(summary_path))["graph"]
    offline = json.load(open(offline_summary_path))["graph"]
    failures = []
    loops, segments = node["loops"]["added"], probe["loop_segments"]
    print("graph: node %d loops, %d GPS factors, %d corrections; offline %d loops, %d GPS factors, %d corrections;"
          " %d marker messages, last with %s loop segments"
          % (loops, node["gps"]["added"], node["corrections"], offline["loops"]["added"], offline["gps"]["added"],
             offline["corrections"], len(segments), segments[-1] if segments else "no"))
    if offline["loops"]["added"] == 0:
        failures.append("the offline run found no loop: the bag does not test loop closure")
    for what in ("loops", "gps"):
        if node[what]["added"] != offline[what]["added"]:
            failures.append("%s factors: node %d, offline %d" % (what, node[what]["added"], offline[what]["added"]))
    if not segments or segments[-1] != loops:
        failures.append("loop markers: last message shows %s segments for %d loops" % (segments[-1:] or "no", loops))
    for f in failures:
        print("FAIL:", f)
    return 1 if failures else 0


def main(argv):
    commands = {"wait-master": lambda a: wait_master(a[0]),
                "wait-subscribed": lambda a: wait_subscribed(a[0], a[1], a[2:]),
                "record": lambda a: record(a[0], a[1]),
                "rviz-topics": lambda a: rviz_topics(a[0]),
                "save-map": lambda a: save_map(a[0], a[1], a[2]),
                "bag-stats": lambda a: bag_stats(a[0], a[1], a[2]),
                "check": lambda a: check(*a),
                "check-graph": lambda a: check_graph(*a)}
    if len(argv) < 2 or argv[1] not in commands:
        print(__doc__)
        return 2
    return commands[argv[1]](argv[2:])


if __name__ == "__main__":
    sys.exit(main(sys.argv))
