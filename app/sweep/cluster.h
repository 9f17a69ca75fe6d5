// The processes a sweep runs on: one (threads only), or the ranks of an MPI job
// (app/sweep/mpi.cc). Internal to app/sweep.cc.
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

namespace app::internal {

// A member's index row after `seed`: status, then the summary figures.
using SweepRow = std::vector<std::string>;

class SweepCluster {
 public:
  virtual ~SweepCluster() = default;
  virtual int rank() const { return 0; }
  virtual int size() const { return 1; }
  virtual int local_size() const { return 1; }  // ranks on this machine
  // Rank > 0: hands a member's row (running, or final) to rank 0.
  virtual void Send(std::size_t /*member*/, const SweepRow& /*row*/) {}
  // Rank 0: a row another rank sent, if one has arrived (never blocks).
  virtual bool Poll(std::size_t* /*member*/, SweepRow* /*row*/) { return false; }
  // Every rank gets rank 0's `value` (a collective call).
  virtual int Broadcast(int value) { return value; }
  // Ends every rank after a failure on this one (a collective could not complete otherwise).
  virtual void Abort() {}
};

// The MPI ranks when this build has MPI and the process was started by mpirun; one process
// otherwise. MPI is finalized when the returned object is destroyed.
std::unique_ptr<SweepCluster> MakeSweepCluster();
bool SweepClusterHasMpi();

}  // namespace app::internal
