#!/usr/bin/env python3
"""Table of a run's memory against bag time (bench/memory_drive.sh writes the samples).

  bench/rss_table.py SAMPLES KEYFRAMES_TUM BAG_START SUMMARY_JSON

SAMPLES: lines "<newest scan stamp> <VmRSS kB>". Prints RSS and keyframes every 10 minutes of
bag time, the RSS growth per hour after the first 10 minutes, and a least-squares fit
RSS = a + b * keyframes over those samples (b: memory per keyframe; the largest residual:
how far RSS strays from growing with the keyframes). On repeated laps keyframes grow nearly
in proportion to time, so the fit cannot tell a per-keyframe from a per-second growth.
"""
import bisect
import json
import sys


def fit_line(xs, ys):
    """Least squares y = a + b * x."""
    n = len(xs)
    mx, my = sum(xs) / n, sum(ys) / n
    sxx = sum((x - mx) ** 2 for x in xs)
    b = sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sxx if sxx > 0 else 0.0
    return my - b * mx, b


def main():
    if len(sys.argv) != 5:
        sys.exit(__doc__)
    samples_path, keyframes_path, start, summary_path = sys.argv[1:]
    start = float(start)
    samples = []
    with open(samples_path) as f:
        for line in f:
            stamp, rss_kb = line.split()
            samples.append((float(stamp) - start, int(rss_kb) / 1024.0))
    with open(keyframes_path) as f:
        keyframe_times = sorted(float(line.split()[0]) - start for line in f if line.strip())
    summary = json.load(open(summary_path))
    if not samples:
        sys.exit("rss_table: no samples")
    # After the last scan the run writes its maps: those samples are reported apart.
    last = samples[-1][0]
    writing = [r for t, r in samples if t == last]
    samples = [s for s in samples if s[0] < last] or samples

    def keyframes_at(t):
        return bisect.bisect_right(keyframe_times, t)

    print(f"{'bag min':>7} {'RSS MiB':>8} {'keyframes':>9}")
    marks = []
    for minute in range(10, int(samples[-1][0] // 60) + 1, 10):
        t, rss = next(s for s in samples if s[0] >= minute * 60)
        marks.append((minute, t, rss, keyframes_at(t)))
        print(f"{minute:>7} {rss:>8.1f} {keyframes_at(t):>9}")
    print(f"peak RSS {summary['peak_rss_mib']:.1f} MiB, {summary['scans']} scans, "
          f"{summary['graph']['keyframes']} keyframes, {summary['graph']['loops']['added']} loops, "
          f"{summary['graph']['gps']['added']} GPS factors, RTF {summary['real_time_factor']:.1f}")
    print(f"RSS at the last scan {samples[-1][1]:.1f} MiB, while writing the outputs up to "
          f"{max(writing):.1f} MiB")
    if len(marks) < 2:
        return
    (m0, t0, r0, k0), (m1, t1, r1, k1) = marks[0], marks[-1]
    hours = (t1 - t0) / 3600.0
    print(f"growth {m0}-{m1} min: {(r1 - r0) / hours:.1f} MiB/h, {(k1 - k0) / hours:.0f} keyframes/h, "
          f"{(r1 - r0) * 1024.0 / max(k1 - k0, 1):.1f} KiB per keyframe added")
    late = [s for s in samples if s[0] >= t0]
    keyframes = [keyframes_at(t) for t, _ in late]
    a, b = fit_line(keyframes, [r for _, r in late])
    worst = max(abs(r - (a + b * k)) for (_, r), k in zip(late, keyframes))
    print(f"fit over {len(late)} samples from minute {m0}: RSS = {a:.1f} MiB + "
          f"{b * 1024.0:.1f} KiB * keyframes, largest residual {worst:.1f} MiB")

if __name__ == "__main__":
    main()
