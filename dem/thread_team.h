// dem/thread_team.h
// A fixed team of threads for the parallel loops of one World::Step (numerics.threads, issue 14).
// The calling thread is member 0; the size() - 1 workers wait for the next job, spinning for a
// short while and then sleeping (std::atomic::wait), so that the few jobs of one step start
// without a system call while a team that is left idle costs no CPU. Run(job) calls job(t) on
// every member t in [0, size()) and returns when all have finished.
//
// The team never decides a result: the loops given to it write disjoint outputs, or partial sums
// over blocks whose bounds do not depend on the team (world.cc), so that a run is bit-identical
// for any number of threads, and whichever member happens to run a block (ForBlocks).
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <thread>
#include <utility>
#include <vector>

namespace dem {

class ThreadTeam {
 public:
  explicit ThreadTeam(int threads);  // threads >= 1 (1: no worker, Run calls job(0) only)
  ~ThreadTeam();
  ThreadTeam(const ThreadTeam&) = delete;
  ThreadTeam& operator=(const ThreadTeam&) = delete;

  int size() const { return static_cast<int>(workers_.size()) + 1; }

  // Calls job(t) for t = 0 .. size() - 1, t = 0 on the calling thread; returns when all are done.
  template <typename Job>
  void Run(Job& job) {
    RunRaw([](void* j, int t) { (*static_cast<Job*>(j))(t); }, &job);
  }

  // Calls job(t, b) exactly once for every block b in [0, blocks), t being the member that runs
  // it. Each member starts on its Share of the blocks, in order (so a member keeps its part of
  // the data from one step to the next), and when its share is done it takes the blocks the
  // others have not yet begun: a member held up (a core that is busy or slower) is helped, not
  // waited for. job must write only its block's outputs (and member t's), never depend on t.
  template <typename Job>
  void ForBlocks(std::size_t blocks, Job& job) {
    const int members = size();
    for (int r = 0; r < members; ++r) {
      cursors_[static_cast<std::size_t>(r)].next.store(Share(blocks, r, members).first,
                                                       std::memory_order_relaxed);
    }
    auto each = [&](int t) {
      for (int k = 0; k < members; ++k) {  // own share first, then the others' in turn
        const int r = (t + k) % members;
        std::atomic<std::size_t>& next = cursors_[static_cast<std::size_t>(r)].next;
        const std::size_t end = Share(blocks, r, members).second;
        for (std::size_t b = next.fetch_add(1, std::memory_order_relaxed); b < end;
             b = next.fetch_add(1, std::memory_order_relaxed)) {
          job(t, b);
        }
      }
    };
    Run(each);  // the job's start publishes the cursors (release), its end the blocks' outputs
  }

  // Member t's share [first, second) of n items: contiguous, in order, sizes differing by <= 1.
  static std::pair<std::size_t, std::size_t> Share(std::size_t n, int t, int members) {
    const std::size_t m = static_cast<std::size_t>(members), k = static_cast<std::size_t>(t);
    return {n * k / m, n * (k + 1) / m};
  }

 private:
  using Fn = void (*)(void*, int);
  void RunRaw(Fn fn, void* ctx);
  void Work(int t);

  // The next unclaimed block of each member's share (ForBlocks), a cache line each.
  struct alignas(64) Cursor {
    std::atomic<std::size_t> next{0};
  };
  std::vector<Cursor> cursors_;
  std::vector<std::jthread> workers_;
  Fn fn_ = nullptr;
  void* ctx_ = nullptr;
  std::atomic<std::uint64_t> generation_{0};  // one more per job; workers wait for a change
  std::atomic<int> pending_{0};               // workers still in the current job
  std::atomic<bool> stop_{false};
};

}  // namespace dem
