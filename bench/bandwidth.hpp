#pragma once
// This machine's memory bandwidth, measured in the same run as the kernels it bounds (STREAM-style,
// McCalpin 1995): a triad a = b + s c (3 arrays, counted as 3 x 8 bytes per element, no write-allocate
// credit) and an in-place update a = s a (2 x 8 bytes per element: read and write of the same line),
// which is the access pattern of the AA-pattern sweep.
namespace suffosion::bench {

struct Bandwidth {
  double triad_gb_s = 0.0;
  double in_place_gb_s = 0.0;
};

// Best of `repeats` passes over arrays of `megabytes` each, with `threads` OpenMP threads.
Bandwidth measure_bandwidth(int threads, double megabytes = 256.0, int repeats = 10);

// This machine's memory latency: ns per load of a chain of dependent loads, one per cache line, visiting the
// lines of `megabytes` in a random cycle (far beyond the caches and the prefetchers' reach), on one thread
// and with `threads` threads each on its own chain at once. What bounds work that reads scattered cold
// lines one after another, as the coupling's mapping and topology do after a sweep has flushed the caches.
struct Latency {
  double one_thread_ns = 0.0;
  double loaded_ns = 0.0;  // each of `threads` chains at once
};
Latency measure_latency(int threads, double megabytes = 256.0);

}  // namespace suffosion::bench
