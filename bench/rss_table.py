#!/usr/bin/env python3
"""Table of a run's memory against bag time (bench/memory_drive.sh writes the samples).

  bench/rss_table.py SAMPLES KEYFRAMES_TUM BAG_START SUMMARY_JSON

SAMPLES: lines "<newest scan stamp> <VmRSS kB>". Prints RSS and keyframes every 10 minutes of
bag time, the RSS growth per hour after the first 10 minutes, and a least-squares fit
RSS = a + b * keyframes + c * hours over those samples: b is the memory per keyframe, c the
growth the keyframe count does not explain.
"""
import bisect
import json
import sys


def solve3(rows, ys):
    """Least squares for y = a + b*x1 + c*x2 (normal equations, 3x3 Gaussian elimination)."""
    m = [[0.0] * 4 for _ in range(3)]
    for (x1, x2), y in zip(rows, ys):
        v = (1.0, x1, x2)
        for i in range(3):
            for j in range(3):
                m[i][j] += v[i] * v[j]
            m[i][3] += v[i] * y
    for col in range(3):
        pivot = max(range(col, 3), key=lambda r: abs(m[r][col]))
        m[col], m[pivot] = m[pivot], m[col]
        for r in range(3):
            if r != col:
                f = m[r][col] / m[col][col]
                m[r] = [a - f * b for a, b in zip(m[r], m[col])]
    return [m[i][3] / m[i][i] for i in range(3)]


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
    if len(marks) < 2:
        return
    (m0, t0, r0, k0), (m1, t1, r1, k1) = marks[0], marks[-1]
    hours = (t1 - t0) / 3600.0
    print(f"growth {m0}-{m1} min: {(r1 - r0) / hours:.1f} MiB/h, {(k1 - k0) / hours:.0f} keyframes/h, "
          f"{(r1 - r0) * 1024.0 / max(k1 - k0, 1):.1f} KiB per keyframe added")
    late = [s for s in samples if s[0] >= t0]
    a, b, c = solve3([(keyframes_at(t), t / 3600.0) for t, _ in late], [r for _, r in late])
    print(f"fit over {len(late)} samples: RSS = {a:.1f} MiB + {b * 1024.0:.1f} KiB * keyframes "
          f"+ {c:.1f} MiB/h * hours")


if __name__ == "__main__":
    main()
