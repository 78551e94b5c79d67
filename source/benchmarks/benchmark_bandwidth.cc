// Memory bandwidth of this machine as a STREAM-like triad a = b + 3 c on
// three arrays far larger than the caches: the bound of an explicit time
// step, which reads the grains' blocks and the interface points once
// (doc/performance.md, "Lower bounds"). Run one copy per core side by side
// for the machine's figure: `build/benchmark_bandwidth &
// build/benchmark_bandwidth`.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <vector>

int
main()
{
  const std::size_t   n = 40'000'000; // 3 x 320 MB
  std::vector<double> a(n, 0.), b(n, 1.), c(n, 2.);
  double              best = 1e30;
  for (int repetition = 0; repetition < 10; ++repetition)
    {
      const auto start = std::chrono::steady_clock::now();
      for (std::size_t i = 0; i < n; ++i)
        a[i] = b[i] + 3. * c[i];
      const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
          .count();
      best = std::min(best, seconds);
    }
  // (a[n / 2] printed so that the loop cannot be dropped.)
  std::printf(
    "triad: %.1f GB/s (3 arrays of %zu doubles, best of 10; a = %g)\n",
    3 * sizeof(double) * n / best / 1e9,
    n,
    a[n / 2]);
}
