// The MPI side of `ratchet sweep` (built with RATCHET_MPI): rank 0 gathers the rows of the
// members the other ranks ran. Only the thread that initialised MPI calls it (the sweep's main
// thread; the member threads never do), so MPI_THREAD_FUNNELED is enough.
#include <cstdlib>
#include <string>

#include "app/sweep/cluster.h"

#ifdef RATCHET_WITH_MPI
#include <mpi.h>
#endif

namespace app::internal {

#ifdef RATCHET_WITH_MPI
namespace {

constexpr int kRowTag = 61;
constexpr char kSep = '\x1f';  // unit separator: never in a status line or a number

// mpirun (OpenMPI) or another PMI launcher started this process.
bool LaunchedByMpirun() {
  return std::getenv("OMPI_COMM_WORLD_SIZE") || std::getenv("PMIX_RANK") || std::getenv("PMI_RANK");
}

class MpiCluster : public SweepCluster {
 public:
  MpiCluster() {
    int initialized = 0;
    MPI_Initialized(&initialized);
    if (!initialized) {
      int provided = 0;
      MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
      owns_ = true;
    }
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
    MPI_Comm local;
    MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, rank_, MPI_INFO_NULL, &local);
    MPI_Comm_size(local, &local_size_);
    MPI_Comm_free(&local);
  }
  ~MpiCluster() override {
    if (owns_) MPI_Finalize();
  }

  int rank() const override { return rank_; }
  int size() const override { return size_; }
  int local_size() const override { return local_size_; }

  void Send(std::size_t member, const SweepRow& row) override {
    std::string msg = std::to_string(member);
    for (const std::string& cell : row) msg += kSep + cell;
    MPI_Send(msg.data(), static_cast<int>(msg.size()), MPI_CHAR, 0, kRowTag, MPI_COMM_WORLD);
  }

  bool Poll(std::size_t* member, SweepRow* row) override {
    int flag = 0;
    MPI_Status status;
    MPI_Iprobe(MPI_ANY_SOURCE, kRowTag, MPI_COMM_WORLD, &flag, &status);
    if (!flag) return false;
    int count = 0;
    MPI_Get_count(&status, MPI_CHAR, &count);
    std::string msg(static_cast<std::size_t>(count), '\0');
    MPI_Recv(
        msg.data(), count, MPI_CHAR, status.MPI_SOURCE, kRowTag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    row->clear();
    std::size_t start = 0;
    bool first = true;
    while (true) {
      const std::size_t end = msg.find(kSep, start);
      const std::string cell = msg.substr(start, end == std::string::npos ? end : end - start);
      if (first) {
        *member = std::stoul(cell);
        first = false;
      } else {
        row->push_back(cell);
      }
      if (end == std::string::npos) break;
      start = end + 1;
    }
    return true;
  }

  int Broadcast(int value) override {
    MPI_Bcast(&value, 1, MPI_INT, 0, MPI_COMM_WORLD);
    return value;
  }

  void Abort() override { MPI_Abort(MPI_COMM_WORLD, 1); }

 private:
  bool owns_ = false;
  int rank_ = 0;
  int size_ = 1;
  int local_size_ = 1;
};

}  // namespace

std::unique_ptr<SweepCluster> MakeSweepCluster() {
  if (LaunchedByMpirun()) return std::make_unique<MpiCluster>();
  return std::make_unique<SweepCluster>();
}

bool SweepClusterHasMpi() { return true; }

#else  // built without MPI: one process, threads only

std::unique_ptr<SweepCluster> MakeSweepCluster() { return std::make_unique<SweepCluster>(); }

bool SweepClusterHasMpi() { return false; }

#endif

}  // namespace app::internal
