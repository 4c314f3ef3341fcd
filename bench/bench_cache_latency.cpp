// What a load costs on this machine, by where its cache line was last
// written: a pointer chase (each load's address comes from the one before,
// so nothing overlaps) over a random cycle through a buffer of KB kilobytes.
//
//   OMP_PROC_BIND=true OMP_PLACES=cores bench_cache_latency [KB ...]
//   (default sizes 256 1024 8192 16384 65536; the binding keeps each thread
//   on its core, without it "own" and "other" blur)
//
// For each size it prints ns per load when
//   - own:   the thread that chases wrote the buffer just before;
//   - other: the other thread wrote it (the line comes from the other core);
//   - pair:  two threads chase buffers of their own at once (does one
//            core's load slow the other's?).
// Two threads are needed (OMP_NUM_THREADS is set to 2 here). The solver's
// step keeps each force block with one thread (BlockQueue) because of what
// "other" shows.
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <numeric>
#include <random>
#include <string>
#include <vector>

namespace {

struct alignas(64) Line {
  std::size_t next;
  char pad[56];
};

// buffer[perm[k]] points to perm[k + 1]: one random cycle through all lines.
void write_cycle(std::vector<Line>& buffer, const std::vector<std::size_t>& perm) {
  for (std::size_t k = 0; k < perm.size(); ++k) buffer[perm[k]].next = perm[(k + 1) % perm.size()];
}

double chase_ns(const std::vector<Line>& buffer, std::size_t start, std::size_t loads, std::size_t& sink) {
  const auto t0 = std::chrono::steady_clock::now();
  std::size_t p = start;
  for (std::size_t k = 0; k < loads; ++k) p = buffer[p].next;
  const auto t1 = std::chrono::steady_clock::now();
  sink += p;
  return std::chrono::duration<double, std::nano>(t1 - t0).count() / double(loads);
}

std::vector<std::size_t> random_cycle(std::size_t lines, unsigned seed) {
  std::vector<std::size_t> perm(lines);
  std::iota(perm.begin(), perm.end(), 0);
  std::shuffle(perm.begin(), perm.end(), std::mt19937_64(seed));
  return perm;
}

// Thread `writer` rewrites the cycle, then thread `reader` chases it once; reps times.
double written_then_read(std::size_t lines, int writer, int reader, std::size_t& sink) {
  std::vector<Line> buffer(lines);
  const std::vector<std::size_t> perm = random_cycle(lines, 1);
  const int reps = int(std::max<std::size_t>(4, 4000000 / lines));
  double total = 0;
#pragma omp parallel num_threads(2)
  for (int r = 0; r < reps; ++r) {
    if (omp_get_thread_num() == writer) write_cycle(buffer, perm);
#pragma omp barrier
    if (omp_get_thread_num() == reader) total += chase_ns(buffer, perm[0], lines, sink);
#pragma omp barrier
  }
  return total / reps;
}

// Both threads chase cycles of their own at once; the slower one's ns per load.
double both_at_once(std::size_t lines, std::size_t& sink) {
  double worst = 0;
#pragma omp parallel num_threads(2) reduction(max : worst) reduction(+ : sink)
  {
    std::vector<Line> buffer(lines);
    const std::vector<std::size_t> perm = random_cycle(lines, unsigned(omp_get_thread_num()) + 1);
    write_cycle(buffer, perm);
    std::size_t mine = 0;
    chase_ns(buffer, perm[0], lines, mine);  // warm
#pragma omp barrier
    worst = chase_ns(buffer, perm[0], std::max<std::size_t>(lines, 20000000), mine);
    sink += mine;
  }
  return worst;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::size_t> sizes_kb;
  for (int a = 1; a < argc; ++a) {
    char* end = nullptr;
    const long kb = std::strtol(argv[a], &end, 10);
    if (*end != '\0' || kb < 4 || kb > (1L << 22)) {
      std::fprintf(stderr, "bench_cache_latency: argument %d: expected a size in KB from 4 to 4194304, got '%s'\n", a,
                   argv[a]);
      return 2;
    }
    sizes_kb.push_back(std::size_t(kb));
  }
  if (sizes_kb.empty()) sizes_kb = {256, 1024, 8192, 16384, 65536};
  omp_set_dynamic(0);
  std::size_t sink = 0;
  std::printf("%10s %10s %10s %10s   (ns per load)\n", "KB", "own", "other", "pair");
  for (const std::size_t kb : sizes_kb) {
    const std::size_t lines = kb * 1024 / sizeof(Line);
    const double own = written_then_read(lines, 0, 0, sink);
    const double other = written_then_read(lines, 0, 1, sink);
    const double pair = both_at_once(lines, sink);
    std::printf("%10zu %10.1f %10.1f %10.1f\n", kb, own, other, pair);
  }
  return sink == 42 ? 1 : 0;  // keeps the chases from being optimised away
}
