#include "app/sweep/sweep.h"

#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <iostream>
#include <mutex>
#include <optional>
#include <thread>

#include "app/io/command_error.h"
#include "app/io/atomic_file.h"
#include "app/io/csv.h"
#include "app/io/diagnostics.h"
#include "app/run/run_lock.h"
#include "app/run/summary.h"
#include "app/run/simulate.h"
#include "app/run/stop_signals.h"
#include "app/sweep/cluster.h"
#include "dem/biaxial/definition.h"

namespace app {

namespace fs = std::filesystem;
using internal::SweepRow;

namespace {

constexpr std::size_t kFigures = std::size(kSweepIndexColumns) - 3;  // after replica, seed, status

std::string OneLine(std::string s) {
  for (char& c : s) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  return s;
}

// The scalar at `path` in a summary, "" when absent. A {value, stderr} map gives its value.
std::string Figure(const YAML::Node& root, std::initializer_list<const char*> path) {
  YAML::Node n = SummaryNode(root, path);
  if (!n.IsDefined()) return "";
  if (n.IsMap() && n["value"].IsDefined()) n.reset(n["value"]);
  return n.IsScalar() ? n.Scalar() : "";
}

SweepRow DoneRow(const std::string& summary_path) {
  const YAML::Node s = YAML::LoadFile(summary_path);
  return {"done",
          Figure(s, {"resilient", "M_R", "value"}),
          Figure(s, {"resilient", "M_R", "stderr"}),
          Figure(s, {"resilient", "zeta", "value"}),
          Figure(s, {"resilient", "zeta", "stderr"}),
          Figure(s, {"permanent", "strain_rate", "value"}),
          Figure(s, {"permanent", "strain_rate", "stderr"}),
          Figure(s, {"hysteresis", "B_L"}),
          Figure(s, {"hysteresis", "B_U"}),
          Figure(s, {"hysteresis", "A_H_fit"}),
          Figure(s, {"permanent", "regime"}),
          Figure(s, {"run", "wall_time_s"}),
          Figure(s, {"loading", "solid_fraction_start"}),
          Figure(s, {"permanent", "decay_exponent", "value"}),
          Figure(s, {"permanent", "decay_exponent", "stderr"}),
          Figure(s, {"hysteresis", "reason"})};
}

SweepRow StatusRow(const std::string& status) {
  SweepRow row(kFigures + 1);
  row[0] = status;
  return row;
}

bool IsFinal(const SweepRow& row) { return row[0] == "done" || row[0].rfind("failed", 0) == 0; }

std::string Reason(const std::exception& e) {
  if (const auto* in = dynamic_cast<const rio::InputError*>(&e)) {
    std::string why;
    for (const rio::Diagnostic& d : in->diagnostics())
      why += (why.empty() ? "" : "; ") + d.ToString();
    if (!why.empty()) return OneLine(why);
  }
  return OneLine(e.what());
}

// Runs one member into its run directory; never throws.
// `skipped`: the member was complete already (--resume), so it took no time now.
SweepRow RunMember(const SweepMember& m, const std::string& dir, bool resume, bool handle_signals,
                   const std::string& compression_cache, bool* skipped) {
  *skipped = false;
  if (!m.def) return StatusRow("failed: " + OneLine(m.error));
  try {
    SimulateOptions o;
    o.out_dir = dir;
    o.resume = resume;
    o.quiet = true;
    o.handle_signals = handle_signals;
    o.compression_cache = compression_cache;
    o.auto_threads = 1;  // members run side by side; a scene may still ask for more
    const SimulateOutcome r = Simulate(*m.def, o);
    if (r.signal != 0) return StatusRow("interrupted");  // not final: --resume continues it
    if (!r.completed) return StatusRow("failed: the run stopped before its end");
    *skipped = r.already_done;
    return DoneRow(r.summary_path);
  } catch (const std::exception& e) {
    return StatusRow("failed: " + Reason(e));
  }
}

std::string IndexCsv(const SweepDef& def, const std::vector<SweepRow>& rows) {
  std::vector<std::string> header{"id"};
  for (const SweepAxis& a : def.axes) header.push_back(a.key);
  for (const char* c : kSweepIndexColumns) header.emplace_back(c);
  std::string out = rio::CsvLine(header) + "\n";
  for (std::size_t i = 0; i < def.members.size(); ++i) {
    const SweepMember& m = def.members[i];
    std::vector<std::string> cells{m.id};
    cells.insert(cells.end(), m.values.begin(), m.values.end());
    cells.push_back(std::to_string(m.replica));
    cells.push_back(std::to_string(m.seed));
    cells.insert(cells.end(), rows[i].begin(), rows[i].end());
    out += rio::CsvLine(cells) + "\n";
  }
  return out;
}

std::string Duration(double s) {
  char buf[32];
  const long t = static_cast<long>(s + 0.5);
  if (t >= 3600) {
    std::snprintf(buf, sizeof(buf), "%ldh%02ldm", t / 3600, (t / 60) % 60);
  } else if (t >= 60) {
    std::snprintf(buf, sizeof(buf), "%ldm%02lds", t / 60, t % 60);
  } else {
    std::snprintf(buf, sizeof(buf), "%lds", t);
  }
  return buf;
}

// sweep.resolved.yaml without what may differ between two spellings of the same sweep: the paths
// of the sweep file and of its base scene (the resolved base scene and the members are kept).
std::string WhatRuns(const std::string& resolved_yaml) {
  YAML::Node n = YAML::Load(resolved_yaml);
  for (const char* key : {"source", "base", "name"}) n.remove(key);
  YAML::Emitter e;
  e << n;
  return e.c_str();
}

// Checks DIR against the sweep (rank 0). "" when the sweep may run there, else why not.
std::string CheckOutDir(const fs::path& dir,
                        const std::string& resolved,
                        bool resume,
                        std::string* details) {
  const fs::path index = dir / "index.csv";
  const fs::path prev = dir / "sweep.resolved.yaml";
  if (!fs::exists(index) && !fs::exists(prev)) return "";
  if (!resume) {
    *details = "use --resume to continue it, or choose another --out directory";
    return dir.string() + " holds a sweep already";
  }
  if (fs::exists(prev) && WhatRuns(rio::ReadWholeFile(prev.string())) != WhatRuns(resolved)) {
    *details = "compare the sweep file with " + prev.string();
    return dir.string() + ": the sweep differs from the one that ran there";
  }
  return "";
}

// This process's members by index: round-robin over the ranks.
std::vector<std::size_t> MembersOfRank(std::size_t n, int rank, int ranks) {
  std::vector<std::size_t> mine;
  for (std::size_t i = static_cast<std::size_t>(rank); i < n;
       i += static_cast<std::size_t>(ranks)) {
    mine.push_back(i);
  }
  return mine;
}

// Threads of this process: `jobs`, or 0 for the cores shared among the ranks of this machine;
// never more than its members (and at least one).
int ThreadCount(int jobs, int local_size, std::size_t members) {
  if (jobs <= 0) {
    const int hw = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    jobs = std::max(1, hw / std::max(1, local_size));
  }
  return static_cast<int>(
      std::min<std::size_t>(static_cast<std::size_t>(jobs), std::max<std::size_t>(1, members)));
}

// The one-line progress display on a terminal (rank 0, not --quiet), redrawn at most twice a
// second unless forced.
class ProgressLine {
 public:
  ProgressLine(bool on, const std::string& name)
      : on_(on), name_(name), start_(Clock::now()), last_draw_(start_ - std::chrono::seconds(1)) {}

  // `ran_this_session`: finished members that were not complete before (for the ETA).
  void Draw(const std::vector<SweepRow>& rows, std::size_t ran_this_session, bool force) {
    if (!on_) return;
    const auto now = Clock::now();
    if (!force && now - last_draw_ < std::chrono::milliseconds(500)) return;
    last_draw_ = now;
    std::size_t done = 0, failed = 0, running = 0;
    for (const SweepRow& r : rows) {
      if (r[0] == "done")
        ++done;
      else if (r[0] == "running")
        ++running;
      else if (r[0].rfind("failed", 0) == 0)
        ++failed;
    }
    const std::size_t n = rows.size();
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    const std::size_t left = n - done - failed;
    std::string eta = "ETA --";
    if (ran_this_session > 0 && left > 0) {
      eta = "ETA " +
            Duration(elapsed / static_cast<double>(ran_this_session) * static_cast<double>(left));
    }
    std::fprintf(stderr, "\r\033[Ksweep %s: %zu/%zu done, %zu running, %zu failed, %s",
                 name_.c_str(), done, n, running, failed, left == 0 ? "finished" : eta.c_str());
    std::fflush(stderr);
  }

  void Finish() const {
    if (on_) std::fputs("\n", stderr);  // keep the last progress line
  }

 private:
  using Clock = std::chrono::steady_clock;
  bool on_;
  std::string name_;
  Clock::time_point start_, last_draw_;
};

// One process's part of a sweep: rank 0 checks DIR, writes the definition and the index; every
// rank runs its members on a pool of threads, whose rows the main thread publishes (rank 0
// into index.csv, the others to rank 0).
class SweepRun {
 public:
  SweepRun(const SweepDef& def, const SweepOptions& opt)
      : def_(def),
        opt_(opt),
        dir_(opt.out_dir),
        n_(def.members.size()),
        cluster_(internal::MakeSweepCluster()),
        rank_(cluster_->rank()),
        ranks_(cluster_->size()),
        root_(rank_ == 0),
        rows_(n_, StatusRow("pending")) {
    result_.index_path = (dir_ / "index.csv").string();
    result_.is_root = root_;
    result_.ranks = ranks_;
    for (const SweepMember& m : def.members) {
      result_.members.push_back({m.id, (dir_ / "members" / m.id).string(), "pending"});
    }
  }

  SweepResult Run() {
    if (!MayRun()) return result_;
    mine_ = MembersOfRank(n_, rank_, ranks_);
    const int jobs = ThreadCount(opt_.jobs, cluster_->local_size(), mine_.size());
    ProgressLine progress(root_ && !opt_.quiet && ::isatty(STDERR_FILENO), def_.name);
    try {
      workers_left_ = mine_.empty() ? 0 : jobs;
      for (int t = 0; t < jobs && !mine_.empty(); ++t) pool_.emplace_back([this] { Work(); });
      PublishUntilDone(&progress);
      for (std::thread& t : pool_) t.join();
    } catch (...) {
      next_ = mine_.size();
      for (std::thread& t : pool_) {
        if (t.joinable()) t.join();
      }
      if (ranks_ > 1) cluster_->Abort();
      throw;
    }
    progress.Finish();
    if (opt_.handle_signals) result_.signal = StopRequested();
    for (std::size_t i = 0; i < n_; ++i) {
      if (!root_ && rows_[i][0] == "pending") continue;
      result_.members[i].status = rows_[i][0];
      if (result_.members[i].failed()) result_.failed.push_back(def_.members[i].id);
    }
    return result_;
  }

 private:
  // A member's row, from a worker to the main thread.
  struct Event {
    std::size_t member;
    SweepRow row;
    bool skipped;
  };

  // Rank 0 checks DIR and writes the definition; the others wait for its verdict. Throws the
  // refusal on rank 0; false on the other ranks when refused.
  bool MayRun() {
    const std::string resolved = ResolvedSweepYaml(def_);
    std::string refusal, details;
    if (root_) {
      try {
        fs::create_directories(dir_);
        dir_lock_.emplace(opt_.out_dir);  // held for the whole sweep
        refusal = CheckOutDir(dir_, resolved, opt_.resume, &details);
        if (refusal.empty()) {
          fs::create_directories(dir_ / "members");
          rio::WriteFileAtomically((dir_ / "sweep.resolved.yaml").string(), resolved);
          rio::WriteFileAtomically(result_.index_path, IndexCsv(def_, rows_));
        }
      } catch (const CommandError& e) {
        refusal = e.what();
        details = e.details();
      } catch (const std::exception& e) {
        refusal = e.what();
      }
    }
    if (cluster_->Broadcast(refusal.empty() ? 1 : 0) == 0) {
      if (root_) throw CommandError(refusal, details);
      return false;
    }
    return true;
  }

  // The shared compressions of the members (DIR/compressions), or "" when not shared.
  std::string CompressionCacheDir() const {
    return opt_.share_compressions ? (dir_ / "compressions").string() : std::string();
  }

  // A worker thread: takes this process's members in order until none is left (or a signal).
  void Work() {
    struct Leave {
      std::atomic<int>& n;
      std::condition_variable& cv;
      ~Leave() {
        --n;
        cv.notify_one();
      }
    } leave{workers_left_, cv_};
    while (true) {
      if (opt_.handle_signals && StopRequested() != 0) return;  // no new member after a signal
      const std::size_t k = next_.fetch_add(1);
      if (k >= mine_.size()) return;
      const std::size_t i = mine_[k];
      Post({i, StatusRow("running"), false});
      bool skipped = false;
      SweepRow row = RunMember(def_.members[i], result_.members[i].dir, opt_.resume,
                               opt_.handle_signals, CompressionCacheDir(), &skipped);
      Post({i, std::move(row), skipped});
    }
  }

  void Post(Event ev) {
    {
      std::lock_guard<std::mutex> lock(mu_);
      events_.push_back(std::move(ev));
    }
    cv_.notify_one();
  }

  // The main thread: publishes rows until every member (rank 0: of every rank) is final, or a
  // signal stopped the workers and all they left is published.
  void PublishUntilDone(ProgressLine* progress) {
    const std::size_t wait_for = root_ ? n_ : mine_.size();
    bool stopped = false;
    while ((root_ ? final_rows_ : finished_here_) < wait_for && !stopped) {
      if (opt_.handle_signals && StopRequested() != 0 && workers_left_ == 0) {
        std::lock_guard<std::mutex> lock(mu_);
        stopped = events_.empty();  // publish what the workers left, then stop
      }
      std::deque<Event> batch;
      {
        std::unique_lock<std::mutex> lock(mu_);
        cv_.wait_for(lock, std::chrono::milliseconds(ranks_ > 1 ? 20 : 250),
                     [&] { return !events_.empty(); });
        batch.swap(events_);
      }
      bool changed = TakeLocal(&batch);
      if (root_) {
        changed = TakeRemote() || changed;
        if (changed) rio::WriteFileAtomically(result_.index_path, IndexCsv(def_, rows_));
      }
      progress->Draw(rows_, ran_this_session_, changed);
    }
  }

  // Rows of this process's workers; a rank > 0 sends each to rank 0. Whether any came.
  bool TakeLocal(std::deque<Event>* batch) {
    for (Event& ev : *batch) {
      const std::size_t i = ev.member;
      if (IsFinal(ev.row)) {
        ++finished_here_;
        if (!ev.skipped) ++ran_this_session_;
        if (!IsFinal(rows_[i])) ++final_rows_;
      }
      if (!root_) cluster_->Send(i, ev.row);
      rows_[i] = std::move(ev.row);
    }
    return !batch->empty();
  }

  // Rank 0: rows the other ranks sent. Whether any came.
  bool TakeRemote() {
    bool changed = false;
    std::size_t i = 0;
    SweepRow row;
    while (cluster_->Poll(&i, &row)) {
      if (i >= n_ || row.size() != kFigures + 1) continue;
      if (IsFinal(row) && !IsFinal(rows_[i])) {
        ++final_rows_;
        ++ran_this_session_;
      }
      rows_[i] = std::move(row);
      changed = true;
    }
    return changed;
  }

  const SweepDef& def_;
  const SweepOptions& opt_;
  const fs::path dir_;
  const std::size_t n_;
  std::unique_ptr<internal::SweepCluster> cluster_;  // first made, last gone (MPI finalize)
  const int rank_, ranks_;
  const bool root_;
  SweepResult result_;
  std::vector<SweepRow> rows_;       // every member's row as this process knows it
  std::optional<DirLock> dir_lock_;  // rank 0 holds the sweep directory for the whole sweep
  std::vector<std::size_t> mine_;    // this process's members
  std::mutex mu_;
  std::condition_variable cv_;
  std::deque<Event> events_;  // rows for the main thread to publish
  std::atomic<std::size_t> next_{0};
  std::atomic<int> workers_left_{0};
  std::vector<std::thread> pool_;
  std::size_t final_rows_ = 0;        // rows that are done or failed (all ranks, on rank 0)
  std::size_t finished_here_ = 0;     // of this process's members
  std::size_t ran_this_session_ = 0;  // finished members that were not complete before
};

}  // namespace

bool SweepMpiEnabled() { return internal::SweepClusterHasMpi(); }

SweepResult RunSweep(const SweepDef& def, const SweepOptions& opt) {
  return SweepRun(def, opt).Run();
}

void RunSweepFile(const std::string& sweep_file, const SweepOptions& opt) {
  const SweepDef def = ReadSweep(sweep_file);
  const SweepResult r = RunSweep(def, opt);
  if (!r.is_root) return;  // rank 0 reports for the whole sweep
  if (r.signal != 0) {
    throw CommandError(opt.out_dir + ": sweep interrupted by " + std::string(SignalName(r.signal)) +
                           "; the running members wrote checkpoints (" + r.index_path + ")",
                       "resume with: ratchet sweep " + sweep_file + " --out " + opt.out_dir +
                           " --resume",
                       128 + r.signal);
  }
  if (!r.failed.empty()) {
    std::string details;
    for (const SweepMemberResult& m : r.members) {
      if (m.failed()) details += (details.empty() ? "" : "\n") + m.id + ": " + m.status;
    }
    std::string ids;
    for (const std::string& id : r.failed) ids += (ids.empty() ? "" : ", ") + id;
    throw CommandError(std::to_string(r.failed.size()) + " of " +
                           std::to_string(r.members.size()) + " sweep members failed (" + ids +
                           "); see " + r.index_path,
                       details);
  }
  if (!opt.quiet) {
    std::cout << "wrote " << opt.out_dir << ": " << r.members.size()
              << " members done (index: " << r.index_path << ")\n";
  }
}

}  // namespace app
