// The SQLite results store of a sweep: one spec per file, one row per finished job (its
// parameters, seed, checks, metrics, trace hash, wall time), each committed on its own (WAL).
// Source: SQLite C API (sqlite.org/c3ref); dsloc sweep schema (scenarios/sweeps/README.md).
#pragma once

#include <cstdint>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "scenarios/expectations.h"
#include "scenarios/sweep/sweep_spec.h"

struct sqlite3;

namespace dsloc {

struct SweepMeta {
  std::string spec_hash;  // 16 hex digits
  std::string spec_file;
  std::vector<std::string> parameters;  // the jobs table has one column "p.<name>" per entry
  std::vector<std::string> metrics;     // ... and one "m.<name>" per entry
  std::int64_t jobs = 0;                // in the whole sweep (all shards), refinement aside
  // Not part of the identity: the spec's text and the dsloc commit of the run that created the
  // store ("" in stores written before they were kept).
  std::string spec_text;
  std::string commit;
};

// A job added after the spec's plan (sweep refine): ids from SweepMeta::jobs on.
struct ExtraJob {
  std::int64_t id = 0;
  int scenario = 0;  // index into the spec's scenarios
  SweepPoint point;
  std::uint64_t seed = 0;
};

struct SweepRow {
  std::int64_t job_id = 0;
  std::string scenario;
  std::uint64_t seed = 0;
  SweepPoint params;
  bool pass = false;
  std::vector<ExpectationResult> checks;
  std::vector<std::optional<double>> metrics;  // one per SweepMeta::metrics entry
  std::string trace_hash;
  double wall_seconds = 0.0;
};

class SweepStore {
 public:
  // Opens (creating when `create`) the file; InputError when it cannot, is locked or is not a
  // sweep store (nothing in the file is changed then).
  static SweepStore Open(const std::string& path, bool create);
  // For reports: never writes, never creates, never changes the journal mode.
  static SweepStore OpenReadOnly(const std::string& path);
  SweepStore(SweepStore&& other) noexcept;
  SweepStore& operator=(SweepStore&&) = delete;
  SweepStore(const SweepStore&) = delete;
  ~SweepStore();

  // The store's spec, if it has one.
  std::optional<SweepMeta> Meta() const;
  // Creates the tables for `meta`, or checks that the store holds the same spec (InputError if
  // not).
  void Bind(const SweepMeta& meta);
  std::set<std::int64_t> FinishedJobs() const;
  // Commits one row (job and checks) in one transaction; false when the job was already there.
  bool Insert(const SweepRow& row);
  // Several rows in one transaction (merge); returns how many were new.
  int InsertAll(const std::vector<SweepRow>& rows);
  std::vector<SweepRow> Rows() const;  // sorted by job id
  // Jobs added by refinement, by id (sweep_extra_jobs.cc).
  std::vector<ExtraJob> ExtraJobs() const;
  // Adds jobs in one transaction; a job id already there must hold the same job.
  void AddExtraJobs(const std::vector<ExtraJob>& jobs);

 private:
  enum class Mode { kRead, kWrite, kCreate };
  static SweepStore OpenMode(const std::string& path, Mode mode);
  SweepStore(sqlite3* db, std::string path) : db_(db), path_(std::move(path)) {}
  void Exec(const std::string& sql) const;
  bool InsertLocked(const SweepRow& row);
  void CreateExtraTables() const;
  void WriteInfo(const SweepMeta& meta) const;
  void ReadInfo();

  sqlite3* db_;
  std::string path_;
  std::optional<SweepMeta> meta_;
};

// Every column but wall time, one tab-separated line per row (for comparing stores).
std::string RowText(const SweepRow& row);

}  // namespace dsloc
