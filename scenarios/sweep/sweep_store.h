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
  std::int64_t jobs = 0;                // in the whole sweep (all shards)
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
  // Opens (creating when `create`) the file; InputError when it cannot or is not a sweep store.
  static SweepStore Open(const std::string& path, bool create);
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

 private:
  SweepStore(sqlite3* db, std::string path) : db_(db), path_(std::move(path)) {}
  void Exec(const std::string& sql) const;
  bool InsertLocked(const SweepRow& row);

  sqlite3* db_;
  std::string path_;
  std::optional<SweepMeta> meta_;
};

// Every column but wall time, one tab-separated line per row (for comparing stores).
std::string RowText(const SweepRow& row);

}  // namespace dsloc
