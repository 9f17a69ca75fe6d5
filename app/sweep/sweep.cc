#include "app/sweep/sweep.h"

#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <deque>
#include <filesystem>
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
#include "dem/lab/biaxial_def.h"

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
                   bool* skipped) {
  *skipped = false;
  if (!m.def) return StatusRow("failed: " + OneLine(m.error));
  try {
    SimulateOptions o;
    o.out_dir = dir;
    o.resume = resume;
    o.quiet = true;
    o.handle_signals = handle_signals;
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

}  // namespace

bool SweepMpiEnabled() { return internal::SweepClusterHasMpi(); }

SweepResult RunSweep(const SweepDef& def, const SweepOptions& opt) {
  const fs::path dir(opt.out_dir);
  const std::size_t n = def.members.size();
  std::unique_ptr<internal::SweepCluster> cluster = internal::MakeSweepCluster();
  const int rank = cluster->rank();
  const int ranks = cluster->size();
  const bool root = rank == 0;

  SweepResult result;
  result.index_path = (dir / "index.csv").string();
  result.is_root = root;
  result.ranks = ranks;
  for (const SweepMember& m : def.members) {
    result.members.push_back({m.id, (dir / "members" / m.id).string(), "pending"});
  }

  // Rank 0 checks DIR and writes the definition; the others wait for its verdict.
  const std::string resolved = ResolvedSweepYaml(def);
  std::vector<SweepRow> rows(n, StatusRow("pending"));
  std::string refusal, details;
  std::optional<DirLock> dir_lock;  // rank 0 holds the sweep directory for the whole sweep
  if (root) {
    try {
      fs::create_directories(dir);
      dir_lock.emplace(opt.out_dir);
      refusal = CheckOutDir(dir, resolved, opt.resume, &details);
      if (refusal.empty()) {
        fs::create_directories(dir / "members");
        rio::WriteFileAtomically((dir / "sweep.resolved.yaml").string(), resolved);
        rio::WriteFileAtomically(result.index_path, IndexCsv(def, rows));
      }
    } catch (const CommandError& e) {
      refusal = e.what();
      details = e.details();
    } catch (const std::exception& e) {
      refusal = e.what();
    }
  }
  if (cluster->Broadcast(refusal.empty() ? 1 : 0) == 0) {
    if (root) throw CommandError(refusal, details);
    return result;
  }

  // This process's members (round-robin over the ranks), run by a pool of threads in order.
  std::vector<std::size_t> mine;
  for (std::size_t i = static_cast<std::size_t>(rank); i < n;
       i += static_cast<std::size_t>(ranks)) {
    mine.push_back(i);
  }
  int jobs = opt.jobs;
  if (jobs <= 0) {
    const int hw = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    jobs = std::max(1, hw / std::max(1, cluster->local_size()));
  }
  jobs = static_cast<int>(
      std::min<std::size_t>(static_cast<std::size_t>(jobs), std::max<std::size_t>(1, mine.size())));

  std::mutex mu;
  std::condition_variable cv;
  struct Event {
    std::size_t member;
    SweepRow row;
    bool skipped;
  };
  std::deque<Event> events;  // rows for the main thread to publish
  std::atomic<std::size_t> next{0};
  std::atomic<int> workers_left{0};
  auto worker = [&] {
    struct Leave {
      std::atomic<int>& n;
      std::condition_variable& cv;
      ~Leave() {
        --n;
        cv.notify_one();
      }
    } leave{workers_left, cv};
    while (true) {
      if (opt.handle_signals && StopRequested() != 0) return;  // no new member after a signal
      const std::size_t k = next.fetch_add(1);
      if (k >= mine.size()) return;
      const std::size_t i = mine[k];
      {
        std::lock_guard<std::mutex> lock(mu);
        events.push_back({i, StatusRow("running"), false});
      }
      cv.notify_one();
      bool skipped = false;
      SweepRow row = RunMember(def.members[i], result.members[i].dir, opt.resume,
                               opt.handle_signals, &skipped);
      {
        std::lock_guard<std::mutex> lock(mu);
        events.push_back({i, std::move(row), skipped});
      }
      cv.notify_one();
    }
  };

  const bool progress = root && !opt.quiet && ::isatty(STDERR_FILENO);
  const auto start = std::chrono::steady_clock::now();
  std::size_t final_rows = 0;        // rows that are done or failed (all ranks, on rank 0)
  std::size_t finished_here = 0;     // of this process's members
  std::size_t ran_this_session = 0;  // finished members that were not complete before
  auto last_draw = start - std::chrono::seconds(1);
  auto draw = [&](bool force) {
    if (!progress) return;
    const auto now = std::chrono::steady_clock::now();
    if (!force && now - last_draw < std::chrono::milliseconds(500)) return;
    last_draw = now;
    std::size_t done = 0, failed = 0, running = 0;
    for (const SweepRow& r : rows) {
      if (r[0] == "done")
        ++done;
      else if (r[0] == "running")
        ++running;
      else if (r[0].rfind("failed", 0) == 0)
        ++failed;
    }
    const double elapsed = std::chrono::duration<double>(now - start).count();
    const std::size_t left = n - done - failed;
    std::string eta = "ETA --";
    if (ran_this_session > 0 && left > 0) {
      eta = "ETA " +
            Duration(elapsed / static_cast<double>(ran_this_session) * static_cast<double>(left));
    }
    std::fprintf(stderr,
                 "\r\033[Ksweep %s: %zu/%zu done, %zu running, %zu failed, %s",
                 def.name.c_str(),
                 done,
                 n,
                 running,
                 failed,
                 left == 0 ? "finished" : eta.c_str());
    std::fflush(stderr);
  };

  std::vector<std::thread> pool;
  try {
    workers_left = mine.empty() ? 0 : jobs;
    for (int t = 0; t < jobs && !mine.empty(); ++t) pool.emplace_back(worker);
    const std::size_t wait_for = root ? n : mine.size();
    bool stopped = false;  // a signal stopped this process's workers, all rows published
    while ((root ? final_rows : finished_here) < wait_for && !stopped) {
      if (opt.handle_signals && StopRequested() != 0 && workers_left == 0) {
        std::lock_guard<std::mutex> lock(mu);
        stopped = events.empty();  // publish what the workers left, then stop
      }
      std::deque<Event> batch;
      {
        std::unique_lock<std::mutex> lock(mu);
        cv.wait_for(
            lock, std::chrono::milliseconds(ranks > 1 ? 20 : 250), [&] { return !events.empty(); });
        batch.swap(events);
      }
      bool changed = false;
      for (Event& ev : batch) {
        const std::size_t i = ev.member;
        if (IsFinal(ev.row)) {
          ++finished_here;
          if (!ev.skipped) ++ran_this_session;
          if (!IsFinal(rows[i])) ++final_rows;
        }
        if (!root) cluster->Send(i, ev.row);
        rows[i] = std::move(ev.row);
        changed = true;
      }
      if (root) {
        std::size_t i = 0;
        SweepRow row;
        while (cluster->Poll(&i, &row)) {
          if (i >= n || row.size() != kFigures + 1) continue;
          if (IsFinal(row) && !IsFinal(rows[i])) {
            ++final_rows;
            ++ran_this_session;
          }
          rows[i] = std::move(row);
          changed = true;
        }
        if (changed) rio::WriteFileAtomically(result.index_path, IndexCsv(def, rows));
      }
      draw(changed);
    }
    for (std::thread& t : pool) t.join();
  } catch (...) {
    next = mine.size();
    for (std::thread& t : pool) {
      if (t.joinable()) t.join();
    }
    if (ranks > 1) cluster->Abort();
    throw;
  }
  if (progress) std::fputs("\n", stderr);  // keep the last progress line
  if (opt.handle_signals) result.signal = StopRequested();

  for (std::size_t i = 0; i < n; ++i) {
    if (!root && rows[i][0] == "pending") continue;
    result.members[i].status = rows[i][0];
    if (result.members[i].failed()) result.failed.push_back(def.members[i].id);
  }
  return result;
}

}  // namespace app
