#include "app/run/simulate.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <set>
#include <sstream>
#include <thread>

#include "app/run/checkpoint_file.h"
#include "app/run/compression_cache.h"
#include "app/io/command_error.h"
#include "app/run/field_outputs.h"
#include "app/run/vtk_series.h"
#include "app/run/fit_run.h"
#include "app/io/atomic_file.h"
#include "app/io/csv.h"
#include "app/io/plot.h"
#include "app/io/version.h"
#include "app/run/run_dir.h"
#include "app/run/run_lock.h"
#include "app/run/plots.h"
#include "app/run/summary.h"
#include "app/run/monotonic_summary.h"
#include "app/run/protocol_record.h"
#include "app/formats/scene_file.h"
#include "app/run/stop_signals.h"
#include "dem/biaxial/driver.h"
#include "dem/state_hash.h"
#include "dem/thread_team.h"

namespace app {

namespace fs = std::filesystem;

namespace {

// The scene's fingerprint a checkpoint carries: a checkpoint of another scene is not resumed.
std::uint64_t SceneHash(const std::string& resolved_scene) {
  dem::Fnv1a64 h;
  h.Bytes(resolved_scene.data(), resolved_scene.size());
  return h.digest();
}

class RunWriter : public biaxial::BiaxialObserver {
 public:
  RunWriter(const biaxial::BiaxialDef& def, const SimulateOptions& opt, std::uint64_t scene_hash,
            double wall_time_before, std::uint64_t keep_bytes)
      : def_(def),
        opt_(opt),
        dir_(opt.out_dir),
        scene_hash_(scene_hash),
        wall_before_(wall_time_before),
        start_(std::chrono::steady_clock::now()),
        timeseries_((fs::path(dir_) / "timeseries.csv").string(), opt.resume && keep_bytes > 0,
                    keep_bytes),
        progress_(!opt.quiet && ::isatty(STDERR_FILENO)) {}

  double WallTime() const {
    return wall_before_ +
           std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }
  int checkpoints() const { return checkpoints_; }
  bool stopped() const { return stop_; }
  int signal() const { return signal_; }

  void OnSample(const biaxial::SampleRow& row) override {
    timeseries_.Append(row);
    last_row_ = row;
  }

  void OnCycle(const biaxial::BiaxialTest& test, const biaxial::CycleRecord& c) override {
    rio::WriteFileAtomically(Path("cycles.csv"), CyclesCsv(test.cycles()));
    const biaxial::OutputDef& o = def_.output;
    const auto& stage = def_.stages[static_cast<std::size_t>(c.stage)];
    const bool last = c.cycle == stage.cycles;
    if (o.vtk_every_cycles > 0 && c.cycle % o.vtk_every_cycles == 0) {
      fs::create_directories(Path("vtk"));
      char name[64];
      std::snprintf(name, sizeof(name), "vtk/cycle_%06d.vtk", c.cycle);
      rio::WriteFileAtomically(Path(name), VtkSnapshot(test));
      WriteVtkSeriesSnapshot(test, c.cycle, Path("vtk"));  // .vtp + series.pvd (app/run/vtk_series.h)
    }
    if (last && snapshot_.valid) {
      if (o.particle_displacements) {
        rio::WriteFileAtomically(Path("particle_displacements.csv"),
                                 ParticleDisplacementsCsv(test, snapshot_));
      }
      if (o.contact_displacements) {
        rio::WriteFileAtomically(Path("contact_displacements.csv"),
                                 ContactDisplacementsCsv(test, snapshot_));
      }
    }
    if (o.mobilised_angle_histogram && last) {
      rio::WriteFileAtomically(Path("mobilised_angle.csv"), MobilisedAngleCsv(test, 20));
    }
    if (o.particle_displacements || o.contact_displacements) snapshot_ = TakeSnapshot(test);
    Progress(test);
  }

  void OnStageEnd(const biaxial::BiaxialTest& test, const biaxial::StageEnd&) override {
    rio::WriteFileAtomically(Path("stages.csv"), StagesCsv(Events(test)));
    const biaxial::StageEnd& e = test.stage_ends().back();
    const auto& s = def_.stages[static_cast<std::size_t>(e.stage)];
    if (progress_) std::fputs("\r\033[K", stderr);
    if (!opt_.quiet && progress_) {
      std::fprintf(stderr, "stage %d (%s) ended at t = %.6g t_s: %s\n", e.stage + 1,
                   s.name.c_str(), e.t_end, e.ended.c_str());
    }
    // The next cyclic stage measures displacements from its own start.
    if (def_.output.particle_displacements || def_.output.contact_displacements) {
      snapshot_ = TakeSnapshot(test);
    }
  }

  void OnCheckpoint(const biaxial::BiaxialTest& test) override {
    std::ostringstream body(std::ios::binary);
    test.Save(body);
    rio::WriteFileAtomically(
        Path("checkpoint.bin"),
        EncodeRunCheckpoint({scene_hash_, timeseries_.Bytes(), WallTime(), body.str()}));
    ++checkpoints_;
    if (opt_.stop_after_checkpoints > 0 && checkpoints_ >= opt_.stop_after_checkpoints) {
      stop_ = true;
    }
  }

  bool KeepGoing() override {
    // SIGINT/SIGTERM: a checkpoint here, at this step boundary (Save is valid after every
    // sample), then stop; the command exits 128 + signal with how to resume.
    if (opt_.handle_signals && StopRequested() != 0 && test_ != nullptr) {
      // Inside a prepared compression no checkpoint is valid: the stage restarts on resume.
      if (test_->CheckpointAllowed()) OnCheckpoint(*test_);
      signal_ = StopRequested();
      stop_ = true;
      return false;
    }
    if (progress_) {
      const auto now = std::chrono::steady_clock::now();
      if (now - last_progress_ > std::chrono::milliseconds(500)) {
        last_progress_ = now;
        if (test_) Progress(*test_);
      }
    }
    return !stop_;
  }

  void Attach(const biaxial::BiaxialTest* test) {
    test_ = test;
    steps_at_start_ = test->steps_done();
    if (def_.output.particle_displacements || def_.output.contact_displacements) {
      snapshot_ = TakeSnapshot(*test);
    }
  }

  std::vector<StageEvent> Events(const biaxial::BiaxialTest& test) const {
    std::vector<StageEvent> ev;
    for (const biaxial::StageEnd& e : test.stage_ends()) {
      const auto& s = def_.stages[static_cast<std::size_t>(e.stage)];
      ev.push_back({e.stage, s.name, biaxial::ToString(s.kind), e.t_start, e.t_end, e.ended});
    }
    return ev;
  }

 private:
  std::string Path(const std::string& name) const { return (fs::path(dir_) / name).string(); }

  void Progress(const biaxial::BiaxialTest& test) {
    if (!progress_) return;
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    const double rate = elapsed > 0 ? (test.steps_done() - steps_at_start_) / elapsed : 0;
    const int stage = test.current_stage();
    std::string what = "done";
    if (stage < static_cast<int>(def_.stages.size())) {
      const auto& s = def_.stages[static_cast<std::size_t>(stage)];
      what = s.name;
      if (s.kind == biaxial::StageKind::kCyclic) {
        what += " cycle " + std::to_string(last_row_.cycle) + "/" + std::to_string(s.cycles);
      }
    }
    const double eta = rate > 0 ? test.steps_remaining() / rate : 0;
    std::fprintf(stderr, "\r\033[Kstage %d/%zu %s  t = %.4g t_s  %.3g steps/s  ETA %.0f s",
                 stage + 1, def_.stages.size(), what.c_str(), test.time(), rate, eta);
    std::fflush(stderr);
  }

  const biaxial::BiaxialDef& def_;
  const SimulateOptions& opt_;
  std::string dir_;
  std::uint64_t scene_hash_;
  double wall_before_;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_progress_{};
  TimeseriesWriter timeseries_;
  bool progress_;
  int checkpoints_ = 0;
  bool stop_ = false;
  int signal_ = 0;
  biaxial::SampleRow last_row_;
  const biaxial::BiaxialTest* test_ = nullptr;
  std::int64_t steps_at_start_ = 0;
  CycleSnapshot snapshot_;
};

// Reads DIR/checkpoint.bin when there is one; a damaged, foreign or other-scene checkpoint is
// refused naming the file.
bool ReadCheckpoint(const std::string& path, std::uint64_t scene_hash, RunCheckpoint* c) {
  if (!fs::exists(path)) return false;
  std::string data;
  try {
    data = rio::ReadWholeFile(path, std::uint64_t{16} << 30);
  } catch (const rio::InputError& e) {
    throw CommandError(path + ": cannot read the checkpoint: " + e.what());
  }
  *c = DecodeRunCheckpoint(data, path);
  if (c->scene_hash != scene_hash) {
    throw CommandError(path + ": a checkpoint of another scene; it is not resumed",
                       "the scene differs from the one of the interrupted run: compare it with " +
                           (fs::path(path).parent_path() / "scene.resolved.yaml").string());
  }
  return true;
}

// A checkpoint continues DIR/timeseries.csv; one written with other columns (by a version of
// ratchet before a column was added) is refused rather than continued with rows of another shape.
void RefuseOtherTimeseriesColumns(const fs::path& dir) {
  const fs::path path = dir / "timeseries.csv";
  std::ifstream in(path);
  std::string first;
  if (!in || !std::getline(in, first)) return;  // nothing to continue: the run rewrites it
  if (first + "\n" == TimeseriesHeader()) return;
  throw CommandError(path.string() + ": written with other columns than this version writes (" +
                         first + "); the run is not resumed",
                     "rerun it in a new --out directory (docs/design.md §8 lists the columns)");
}

void RestoreOrRefuse(const RunCheckpoint& checkpoint, const std::string& path,
                     biaxial::BiaxialTest* test) {
  std::istringstream in(checkpoint.body, std::ios::binary);
  try {
    test->Restore(in);
  } catch (const std::exception& e) {
    throw CommandError(path + ": damaged checkpoint (" + e.what() + "); it is not resumed");
  }
}

// The entries of `dir` (names), to remove what a refused run created and nothing else.
std::set<std::string> Entries(const fs::path& dir) {
  std::set<std::string> names;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) names.insert(e.path().filename().string());
  return names;
}

// A run refused before its first checkpoint leaves the directory as it found it: what it
// created is removed (the directory too, if it created it). Disarmed once a checkpoint exists,
// from which the run can be resumed.
class CleanupOnFailure {
 public:
  CleanupOnFailure(fs::path dir, bool created, std::set<std::string> before)
      : dir_(std::move(dir)), created_(created), before_(std::move(before)) {}
  ~CleanupOnFailure() {
    if (!armed_) return;
    std::error_code ec;
    if (created_) {
      fs::remove_all(dir_, ec);
      return;
    }
    for (const std::string& name : Entries(dir_)) {
      if (!before_.count(name) && name != kLockFileName) fs::remove_all(dir_ / name, ec);
    }
  }
  void Disarm() { armed_ = false; }

 private:
  fs::path dir_;
  bool created_;
  std::set<std::string> before_;
  bool armed_ = true;
};

// Removes the temporary files of atomic writes (NAME.tmp.PID) a killed process left behind in
// the run directory. Called with the directory's lock held.
void RemoveStaleTemporaries(const fs::path& dir) {
  for (const std::string& name : Entries(dir)) {
    const std::size_t at = name.rfind(".tmp.");
    if (at == std::string::npos || at + 5 == name.size()) continue;
    if (name.find_first_not_of("0123456789", at + 5) != std::string::npos) continue;
    std::error_code ec;
    if (fs::is_regular_file(dir / name, ec)) fs::remove(dir / name, ec);
  }
}

// What the summary says about how the run went: counts, the preparation of the sample, one line
// per stage, and the warnings of stages that ended badly (also printed).
RunFacts FactsOf(const biaxial::BiaxialTest& test, const RunWriter& writer, const biaxial::BiaxialDef& def,
                 const std::string& out_dir) {
  RunFacts facts;
  facts.steps = test.steps_done();
  facts.wall_time_s = writer.WallTime();
  facts.particles = static_cast<int>(test.world().num_particles());
  facts.solid_fraction_start = test.CyclingStartSolidFraction();
  facts.monotonic = biaxial::AnalyseMonotonic(biaxial::LastMonotonicStage(test.monotonic_points()));
  for (const biaxial::StageEnd& e : test.stage_ends()) {  // the last protocol stage
    if (def.stages[static_cast<std::size_t>(e.stage)].kind != biaxial::StageKind::kProtocol) continue;
    facts.protocol_stage = e.stage;
    facts.protocol_ended = e.ended;
  }
  facts.protocol = ProtocolStageCycles(test.protocol_cycles(), facts.protocol_stage);
  const auto& ends = test.stage_ends();
  for (std::size_t i = 0; i < ends.size(); ++i) {
    const biaxial::StageEnd& e = ends[i];
    if (e.preparation_friction > 0) {
      facts.preparation_friction = e.preparation_friction;
      facts.preparation_trials = e.preparation_trials;
    }
    const auto& s = def.stages[static_cast<std::size_t>(e.stage)];
    facts.stage_lines.push_back(s.name + ": " + e.ended);
    if (e.ended.find("warning") != std::string::npos) {
      facts.warnings.push_back("stage " + s.name + ": " + e.ended);
    }
    // A compression that ran out of max_time left the sample loose or unbalanced: every result
    // measured after it is unreliable, and the summary and the terminal say so.
    if (s.kind == biaxial::StageKind::kCompression && e.ended.rfind("max_time reached", 0) == 0 &&
        i + 1 < ends.size()) {
      const std::string w = "results after stage " + s.name +
                            " are unreliable: it ended on max_time without equilibrium "
                            "(raise its until.max_time or relax its criteria)";
      facts.warnings.push_back(w);
      std::cerr << "ratchet: warning: " << out_dir << ": " << w << '\n';
    }
  }
  const std::string inertial = InertialWarning(def, facts.monotonic);
  if (!inertial.empty()) {
    facts.warnings.push_back(inertial);
    std::cerr << "ratchet: warning: " << out_dir << ": " << inertial << '\n';
  }
  return facts;
}

// The results of a finished run: cycles.csv, the plots, the run's own hysteresis fit and then
// summary.yaml, written once with the fit's block in it (docs/design.md §8).
void WriteResults(const biaxial::BiaxialDef& def, const biaxial::BiaxialTest& test, const RunFacts& facts,
                  const SimulateOptions& opt, SimulateOutcome* outcome) {
  const fs::path dir(opt.out_dir);
  rio::WriteFileAtomically((dir / "cycles.csv").string(), CyclesCsv(test.cycles()));
  if (facts.protocol_stage >= 0) {  // the record and the table it was run to (protocol_record.h)
    rio::WriteFileAtomically((dir / "protocol_record.csv").string(),
                             ProtocolRecordCsv(def, facts.protocol_stage, facts.protocol,
                                               facts.protocol_ended, Version()));
    rio::WriteFileAtomically((dir / "protocol_run.yaml").string(),
                             ProtocolRunYaml(def, facts.protocol_stage));
  }
  std::string summary = SummaryYaml(def, test.cycles(), facts, &outcome->unmeasured);
  if (def.output.plots) WriteRunPlots(opt.out_dir);
  if (def.output.plots && facts.monotonic.stage >= 0) {
    WriteMonotonicPlot(opt.out_dir, biaxial::LastMonotonicStage(test.monotonic_points()));
  }
  if (!test.cycles().empty()) {
    std::string failure;
    summary = FitOwnRun(opt.out_dir, summary, &failure);
    if (!failure.empty()) {
      std::cerr << "ratchet: warning: " << opt.out_dir << ": hysteresis not fitted: " << failure
                << '\n';
    }
  }
  rio::WriteFileAtomically(outcome->summary_path, summary);
}

}  // namespace

SimulateOutcome Simulate(const biaxial::BiaxialDef& def, const SimulateOptions& opt) {
  SimulateOutcome outcome;
  const fs::path dir(opt.out_dir);
  const bool created = !fs::exists(dir);
  if (!created && !fs::is_directory(dir)) {
    throw CommandError(opt.out_dir + ": exists and is not a directory",
                       "choose another --out directory");
  }
  fs::create_directories(dir);
  std::optional<CleanupOnFailure> cleanup;
  if (created) cleanup.emplace(dir, true, std::set<std::string>{});
  const DirLock lock(opt.out_dir);
  // With the lock held, a temporary file of an atomic write can only be left by a process that
  // was killed in the middle of that write.
  RemoveStaleTemporaries(dir);
  const std::string resolved = ResolvedSceneYaml(def);
  // The number of threads changes no result: a run resumes with any (the hash leaves it out).
  biaxial::BiaxialDef run_def = def;
  run_def.numerics.threads = 0;
  const std::uint64_t scene_hash = SceneHash(ResolvedSceneYaml(run_def));
  // `auto`: every core for a generated sample of at least kAutoThreadsFrom disks, one thread
  // below (and for a particle file), where a second thread was measured not to pay
  // (docs/engine.md, "Threads": on a quiet machine 2 threads ran the default 400-disk scene in
  // twice the time of one, broke even at 4000 disks with Verlet + Hooke and gave 1.5-1.7x at
  // 10,000); a sweep's members take one each (opt.auto_threads).
  constexpr int kAutoThreadsFrom = 10000;
  const bool large = def.sample.particle_file.empty() && def.sample.particles >= kAutoThreadsFrom;
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  run_def.numerics.threads = def.numerics.threads > 0 ? def.numerics.threads
                             : opt.auto_threads > 0   ? opt.auto_threads
                             : large                  ? cores
                                                      : 1;
  const std::string ckpt_path = (dir / "checkpoint.bin").string();
  outcome.summary_path = (dir / "summary.yaml").string();

  RunCheckpoint checkpoint;
  bool have_checkpoint = false;
  if (opt.resume) {
    have_checkpoint = ReadCheckpoint(ckpt_path, scene_hash, &checkpoint);
    if (!have_checkpoint && fs::exists(outcome.summary_path)) {
      if (cleanup) cleanup->Disarm();
      outcome.already_done = true;
      outcome.completed = true;
      return outcome;
    }
  } else if (fs::exists(ckpt_path) || fs::exists(outcome.summary_path)) {
    if (cleanup) cleanup->Disarm();
    throw CommandError(opt.out_dir + " holds a run already",
                       "use --resume to continue it, or choose another --out directory");
  }
  // A fresh run (or a --resume with nothing to resume) that is refused removes what it wrote.
  if (!have_checkpoint && !cleanup) cleanup.emplace(dir, false, Entries(dir));
  if (have_checkpoint && cleanup) cleanup->Disarm();

  // The sample is built (and refused: particle file, placement) before anything is written.
  biaxial::BiaxialTest test(run_def);
  if (have_checkpoint) {
    RefuseOtherTimeseriesColumns(dir);
    RestoreOrRefuse(checkpoint, ckpt_path, &test);
  } else {
    rio::WriteFileAtomically((dir / "scene.resolved.yaml").string(), resolved);
  }
  std::optional<StopSignals> signals;
  if (opt.handle_signals && !StopSignalsInstalled()) signals.emplace();  // (a sweep has them)
  // A fresh run may start at its first loading stage from a shared compression.
  std::optional<CompressionKey> key;
  std::optional<SharedCompression> shared;
  if (!have_checkpoint && !opt.compression_cache.empty()) key = SharedCompressionKey(def);
  if (key) {
    shared = StartFromSharedCompression(def, *key, opt.compression_cache, opt.handle_signals, &test);
    if (!shared) {  // a stop signal while waiting for it or computing it: nothing to keep
      outcome.signal = StopRequested();
      return outcome;
    }
    rio::WriteFileAtomically((dir / "timeseries.csv").string(), shared->timeseries);
  }
  SimulateOptions o = opt;
  o.resume = have_checkpoint || shared.has_value();  // timeseries.csv is continued
  RunWriter writer(def, o, scene_hash,
                   have_checkpoint ? checkpoint.wall_time_s : shared ? shared->wall_time_s : 0.0,
                   have_checkpoint ? checkpoint.timeseries_bytes
                   : shared        ? shared->timeseries.size()
                                   : 0);
  writer.Attach(&test);
  if (have_checkpoint) {
    // Tables are rewritten from the restored records so they match the checkpoint exactly.
    rio::WriteFileAtomically((dir / "cycles.csv").string(), CyclesCsv(test.cycles()));
    rio::WriteFileAtomically((dir / "stages.csv").string(), StagesCsv(writer.Events(test)));
  }
  if (shared) {
    // Where the run would have written them at the end of its compression.
    rio::WriteFileAtomically((dir / "stages.csv").string(), StagesCsv(writer.Events(test)));
    rio::WriteFileAtomically((dir / "compression_cache.yaml").string(),
                             CompressionRecordYaml(*key, *shared));
    writer.OnCheckpoint(test);
    if (!opt.quiet && ::isatty(STDERR_FILENO)) {
      std::fprintf(stderr, "stages 1-%zu: the shared compression %s (%s)\n", key->stages,
                   key->hex.c_str(), shared->computed ? "computed" : "from the cache");
    }
  }
  bool finished = false;
  try {
    finished = test.Run(&writer);
  } catch (...) {
    // A run refused before its first checkpoint leaves nothing; after one, it is kept.
    if (cleanup && writer.checkpoints() > 0) cleanup->Disarm();
    throw;
  }
  if (cleanup && (writer.checkpoints() > 0 || finished)) cleanup->Disarm();
  if (::isatty(STDERR_FILENO) && !opt.quiet) std::fputs("\r\033[K", stderr);
  if (!finished) {
    outcome.completed = false;
    outcome.signal = writer.signal();
    return outcome;
  }

  WriteResults(def, test, FactsOf(test, writer, def, opt.out_dir), opt, &outcome);
  fs::remove(ckpt_path);
  outcome.completed = true;
  return outcome;
}

}  // namespace app
