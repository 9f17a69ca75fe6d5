// dem/thread_team.cc
#include "dem/thread_team.h"

#include <chrono>

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#endif

namespace dem {

namespace {
// How long a wait spins before it sleeps: longer than the gap between the jobs of one step, short
// enough that a member whose partner is off the CPU (a busy machine) soon gives its core away.
constexpr std::chrono::microseconds kSpinTime{20};

inline void Relax() {
#if defined(__x86_64__) || defined(__i386__)
  _mm_pause();
#else
  std::this_thread::yield();
#endif
}

// Spins while value == old, for kSpinTime at most, then sleeps in value.wait(old).
template <typename T>
void Await(const std::atomic<T>& value, T old) {
  const auto until = std::chrono::steady_clock::now() + kSpinTime;
  for (int k = 1; value.load(std::memory_order_acquire) == old; ++k) {
    if (k % 64 != 0) {
      Relax();
    } else if (std::chrono::steady_clock::now() > until) {
      value.wait(old, std::memory_order_acquire);
    }
  }
}
}  // namespace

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
  for (int p = pending_.load(std::memory_order_acquire); p != 0;
       p = pending_.load(std::memory_order_acquire)) {
    Await(pending_, p);
  }
}

void ThreadTeam::Work(int t) {
  std::uint64_t seen = 0;
  for (;;) {
    Await(generation_, seen);
    seen = generation_.load(std::memory_order_acquire);
    if (stop_.load(std::memory_order_relaxed)) return;
    fn_(ctx_, t);
    if (pending_.fetch_sub(1, std::memory_order_acq_rel) == 1) pending_.notify_one();
  }
}

}  // namespace dem
