// How fast this machine streams memory to one core and to two: each thread
// sums a buffer of its own of MB megabytes, ten times over, and the best of
// five such passes gives GB/s for all threads together. First, for
// comparison, the same count of multiply-adds on registers alone, per
// thread: there two threads take as long as one when the cores are free.
//
//   bench_bandwidth [MB ...]      (default sizes 1 8 32 128)
//
// Arithmetic scales with the cores when they are free; reading memory need
// not, when other programs share it. bench/compare.sh runs this beside the
// settling benchmark to show what the machine gives two threads against one
// at that moment (docs/performance.md).
#include <omp.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

int main(int argc, char** argv) {
  std::vector<long> sizes;
  for (int a = 1; a < argc; ++a) {
    char* end = nullptr;
    const long mb = std::strtol(argv[a], &end, 10);
    if (end == argv[a] || *end != '\0' || mb < 1 || mb > 4096) {
      std::fprintf(stderr, "bench_bandwidth: size '%s' must be a whole number of megabytes, 1 to 4096\n", argv[a]);
      return 2;
    }
    sizes.push_back(mb);
  }
  if (sizes.empty()) sizes = {1, 8, 32, 128};
  for (const int threads : {1, 2}) {
    double best = 1e30, sum = 0;
    for (int pass = 0; pass < 3; ++pass) {
      const double t0 = omp_get_wtime();
#pragma omp parallel num_threads(threads) reduction(+ : sum)
      {
        double x[16];
        for (int l = 0; l < 16; ++l) x[l] = 1.0 + l + omp_get_thread_num();
        for (long k = 0; k < 100000000; ++k) {
#pragma omp simd
          for (int l = 0; l < 16; ++l) x[l] = x[l] * 1.0000001 + 1e-9;
        }
        for (int l = 0; l < 16; ++l) sum += x[l];
      }
      best = std::min(best, omp_get_wtime() - t0);
    }
    std::printf("arithmetic, %d thread(s), 1.6e9 multiply-adds each: %.3f s%s\n", threads, best, sum < 0 ? " " : "");
  }
  std::printf("MB per thread  threads  GB/s (all threads)\n");
  for (const long mb : sizes) {
    const long n = mb * 1024 * 1024 / long(sizeof(double));
    for (const int threads : {1, 2}) {
      std::vector<double> a(std::size_t(n) * threads, 1.0);
      double best = 1e30, sum = 0;
      for (int pass = 0; pass < 5; ++pass) {
        const double t0 = omp_get_wtime();
#pragma omp parallel num_threads(threads) reduction(+ : sum)
        {
          const double* p = a.data() + long(omp_get_thread_num()) * n;
          for (int r = 0; r < 10; ++r) {
#pragma omp simd reduction(+ : sum)
            for (long k = 0; k < n; ++k) sum += p[k];
          }
        }
        best = std::min(best, omp_get_wtime() - t0);
      }
      std::printf("%13ld  %7d  %6.1f%s\n", mb, threads, 10.0 * double(n) * sizeof(double) * threads / best / 1e9,
                  sum < 0 ? " " : "");  // sum printed never, used always: the loop stays
    }
  }
  return 0;
}
