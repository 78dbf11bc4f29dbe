// The results store's tables beside the jobs: the spec's text and commit (info) and the jobs
// refinement added after the spec's plan (extra_jobs).
// Source: SQLite C API (sqlite.org/c3ref); dsloc sweep schema (scenarios/sweeps/README.md).
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/io/input_error.h"
#include "scenarios/sweep/sqlite_statement.h"
#include "scenarios/sweep/sweep_store.h"
#include "sim/trace_format.h"

namespace dsloc {
namespace {

bool HasTable(sqlite3* db, const std::string& name) {
  Statement q(db, "SELECT count(*) FROM sqlite_master WHERE type = 'table' AND name = ?");
  q.Text(1, name);
  return q.Step() && q.ColInt(0) > 0;
}

SweepPoint ParsePoint(const std::string& text) {
  SweepPoint p;
  const Json j = Json::parse(text);
  for (const auto& [k, v] : j.items()) p.emplace_back(k, v.get<double>());
  std::sort(p.begin(), p.end());
  return p;
}

}  // namespace

void SweepStore::CreateExtraTables() const {
  Exec(
      "CREATE TABLE IF NOT EXISTS info(spec_hash TEXT NOT NULL, key TEXT NOT NULL, value TEXT "
      "NOT NULL, UNIQUE(spec_hash, key))");
  Exec(
      "CREATE TABLE IF NOT EXISTS extra_jobs(spec_hash TEXT NOT NULL, job_id INTEGER NOT NULL, "
      "scenario INTEGER NOT NULL, params TEXT NOT NULL, seed INTEGER NOT NULL, "
      "UNIQUE(spec_hash, job_id))");
}

void SweepStore::WriteInfo(const SweepMeta& meta) const {
  for (const auto& [key, value] : {std::make_pair(std::string("spec_text"), meta.spec_text),
                                   std::make_pair(std::string("commit"), meta.commit)}) {
    Statement ins(db_, "INSERT OR IGNORE INTO info VALUES (?, ?, ?)");
    ins.Text(1, meta.spec_hash);
    ins.Text(2, key);
    ins.Text(3, value);
    ins.Step();
  }
}

void SweepStore::ReadInfo() {
  if (!meta_ || !HasTable(db_, "info")) return;
  Statement q(db_, "SELECT key, value FROM info WHERE spec_hash = ?");
  q.Text(1, meta_->spec_hash);
  while (q.Step()) {
    if (q.ColText(0) == "spec_text") meta_->spec_text = q.ColText(1);
    if (q.ColText(0) == "commit") meta_->commit = q.ColText(1);
  }
}

std::vector<ExtraJob> SweepStore::ExtraJobs() const {
  std::vector<ExtraJob> out;
  if (!meta_ || !HasTable(db_, "extra_jobs")) return out;
  Statement q(db_,
              "SELECT job_id, scenario, params, seed FROM extra_jobs WHERE spec_hash = ? "
              "ORDER BY job_id");
  q.Text(1, meta_->spec_hash);
  while (q.Step()) {
    ExtraJob j;
    j.id = q.ColInt(0);
    j.scenario = static_cast<int>(q.ColInt(1));
    try {
      j.point = ParsePoint(q.ColText(2));
    } catch (const std::exception&) {
      throw InputError(path_ + ": extra job " + std::to_string(j.id) + ": bad parameters '" +
                       q.ColText(2) + "'");
    }
    j.seed = static_cast<std::uint64_t>(q.ColInt(3));
    out.push_back(j);
  }
  return out;
}

void SweepStore::AddExtraJobs(const std::vector<ExtraJob>& jobs) {
  if (!meta_) throw std::logic_error("SweepStore::AddExtraJobs before Bind");
  Exec("BEGIN IMMEDIATE");
  try {
    CreateExtraTables();
    for (const ExtraJob& j : jobs) {
      Statement ins(db_, "INSERT OR IGNORE INTO extra_jobs VALUES (?, ?, ?, ?, ?)");
      ins.Text(1, meta_->spec_hash);
      ins.Int(2, j.id);
      ins.Int(3, j.scenario);
      ins.Text(4, PointJson(j.point));
      ins.Int(5, static_cast<std::int64_t>(j.seed));
      ins.Step();
      if (sqlite3_changes(db_) == 0) {
        Statement q(db_,
                    "SELECT scenario, params, seed FROM extra_jobs WHERE spec_hash = ? AND "
                    "job_id = ?");
        q.Text(1, meta_->spec_hash);
        q.Int(2, j.id);
        if (!q.Step() || q.ColInt(0) != j.scenario || q.ColText(1) != PointJson(j.point) ||
            q.ColInt(2) != static_cast<std::int64_t>(j.seed)) {
          throw InputError(path_ + ": extra job " + std::to_string(j.id) +
                           " is already there with another scenario, point or seed");
        }
      }
    }
    Exec("COMMIT");
  } catch (...) {
    Exec("ROLLBACK");
    throw;
  }
}

}  // namespace dsloc
