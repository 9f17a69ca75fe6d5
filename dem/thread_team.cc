// dem/thread_team.cc
#include "dem/thread_team.h"

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#endif

namespace dem {

namespace {
// Spins before a wait sleeps: a few tens of microseconds, longer than the gap between the jobs
// of one step, far shorter than a step of a large scene.
constexpr int kSpins = 4000;

inline void Relax() {
#if defined(__x86_64__) || defined(__i386__)
  _mm_pause();
#else
  std::this_thread::yield();
#endif
}
}  // namespace

int HardwareThreads() {
  const unsigned n = std::thread::hardware_concurrency();
  return n == 0 ? 1 : static_cast<int>(n);
}

ThreadTeam::ThreadTeam(int threads) {
  const int workers = threads > 1 ? threads - 1 : 0;
  workers_.reserve(static_cast<std::size_t>(workers));
  for (int t = 1; t <= workers; ++t) workers_.emplace_back([this, t] { Work(t); });
}

ThreadTeam::~ThreadTeam() {
  stop_.store(true, std::memory_order_relaxed);
  generation_.fetch_add(1, std::memory_order_release);
  generation_.notify_all();
  workers_.clear();  // joins
}

void ThreadTeam::RunRaw(Fn fn, void* ctx) {
  if (workers_.empty()) {
    fn(ctx, 0);
    return;
  }
  fn_ = fn;
  ctx_ = ctx;
  pending_.store(static_cast<int>(workers_.size()), std::memory_order_relaxed);
  generation_.fetch_add(1, std::memory_order_release);
  generation_.notify_all();
  fn(ctx, 0);
  int spins = 0;
  for (int p = pending_.load(std::memory_order_acquire); p != 0;
       p = pending_.load(std::memory_order_acquire)) {
    if (++spins < kSpins) {
      Relax();
    } else {
      pending_.wait(p, std::memory_order_acquire);
    }
  }
}

void ThreadTeam::Work(int t) {
  std::uint64_t seen = 0;
  for (;;) {
    int spins = 0;
    std::uint64_t g = generation_.load(std::memory_order_acquire);
    while (g == seen) {
      if (++spins < kSpins) {
        Relax();
      } else {
        generation_.wait(seen, std::memory_order_acquire);
      }
      g = generation_.load(std::memory_order_acquire);
    }
    seen = g;
    if (stop_.load(std::memory_order_relaxed)) return;
    fn_(ctx_, t);
    if (pending_.fetch_sub(1, std::memory_order_acq_rel) == 1) pending_.notify_one();
  }
}

}  // namespace dem
