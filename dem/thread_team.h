// dem/thread_team.h
// A fixed team of threads for the parallel loops of one World::Step (numerics.threads, issue 14).
// The calling thread is member 0; the size() - 1 workers wait for the next job, spinning for a
// short while and then sleeping (std::atomic::wait), so that the few jobs of one step start
// without a system call while a team that is left idle costs no CPU. Run(job) calls job(t) on
// every member t in [0, size()) and returns when all have finished.
//
// The team never decides a result: the loops given to it write disjoint outputs, or partial sums
// over blocks whose bounds do not depend on the team (world.cc), so that a run is bit-identical
// for any number of threads.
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

  // Member t's share [first, second) of n items: contiguous, in order, sizes differing by <= 1.
  static std::pair<std::size_t, std::size_t> Share(std::size_t n, int t, int members) {
    const std::size_t m = static_cast<std::size_t>(members), k = static_cast<std::size_t>(t);
    return {n * k / m, n * (k + 1) / m};
  }

 private:
  using Fn = void (*)(void*, int);
  void RunRaw(Fn fn, void* ctx);
  void Work(int t);

  std::vector<std::jthread> workers_;
  Fn fn_ = nullptr;
  void* ctx_ = nullptr;
  std::atomic<std::uint64_t> generation_{0};  // one more per job; workers wait for a change
  std::atomic<int> pending_{0};               // workers still in the current job
  std::atomic<bool> stop_{false};
};

}  // namespace dem
