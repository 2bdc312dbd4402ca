#pragma once
// Process resource figures for run summaries and benchmarks (Linux /proc and getrusage).

namespace liosam {

/// Peak resident set size of this process so far, in MiB.
double peakRssMiB();

/// CPU time (user + system) of this process so far, in seconds.
double cpuSeconds();

}  // namespace liosam
