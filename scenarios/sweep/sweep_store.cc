// SQLite results store of a sweep.
// Source: SQLite C API (sqlite.org/c3ref), WAL mode (sqlite.org/wal.html).
#include "scenarios/sweep/sweep_store.h"

#include <sqlite3.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "core/io/input_error.h"
#include "scenarios/sweep/sqlite_statement.h"

namespace dsloc {
namespace {

std::string Join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : "\n") + x;
  return s;
}

std::vector<std::string> Split(const std::string& s) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (!s.empty() && start <= s.size()) {
    const std::size_t end = s.find('\n', start);
    out.push_back(s.substr(start, end == std::string::npos ? std::string::npos : end - start));
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return out;
}

std::string Quote(const std::string& column) { return '"' + column + '"'; }

std::string Num(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

}  // namespace

SweepStore SweepStore::Open(const std::string& path, bool create) {
  return OpenMode(path, create ? Mode::kCreate : Mode::kWrite);
}

SweepStore SweepStore::OpenReadOnly(const std::string& path) { return OpenMode(path, Mode::kRead); }

SweepStore SweepStore::OpenMode(const std::string& path, Mode mode) {
  if (mode != Mode::kCreate && !std::filesystem::exists(path)) {
    throw InputError(path + ": no such results store");
  }
  if (std::filesystem::exists(path) && !std::filesystem::is_regular_file(path)) {
    throw InputError(path + ": not a regular file (a results store is an SQLite file)");
  }
  sqlite3* db = nullptr;
  const int flags = mode == Mode::kRead     ? SQLITE_OPEN_READONLY
                    : mode == Mode::kCreate ? SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE
                                            : SQLITE_OPEN_READWRITE;
  if (sqlite3_open_v2(path.c_str(), &db, flags, nullptr) != SQLITE_OK) {
    const std::string msg = db ? sqlite3_errmsg(db) : "out of memory";
    sqlite3_close(db);
    throw InputError(path + ": cannot open results store: " + msg);
  }
  SweepStore s(db, path);
  // Readers give up on a lock at once (a clear message); writers wait for each other.
  sqlite3_busy_timeout(db, mode == Mode::kRead ? 2000 : 600000);
  try {
    // Nothing is changed before the file is known to be empty or a sweep store.
    int tables = 0, sweep = 0;
    {
      Statement q(db,
                  "SELECT count(*), count(CASE WHEN name = 'sweep' THEN 1 END) FROM sqlite_master");
      if (q.Step()) {
        tables = static_cast<int>(q.ColInt(0));
        sweep = static_cast<int>(q.ColInt(1));
      }
    }
    if (tables > 0 && sweep == 0) {
      throw InputError(path +
                       ": not a dsloc sweep store (an SQLite database with other tables; "
                       "left unchanged)");
    }
    if (mode != Mode::kRead) {
      s.Exec("PRAGMA journal_mode=WAL");
      s.Exec("PRAGMA synchronous=NORMAL");
    }
    if (sweep == 0) return s;
    Statement q(db, "SELECT spec_hash, spec_file, parameters, metrics, jobs FROM sweep");
    if (q.Step()) {
      SweepMeta m;
      m.spec_hash = q.ColText(0);
      m.spec_file = q.ColText(1);
      m.parameters = Split(q.ColText(2));
      m.metrics = Split(q.ColText(3));
      m.jobs = q.ColInt(4);
      s.meta_ = m;
    }
    s.ReadInfo();
  } catch (const std::runtime_error& e) {
    if (dynamic_cast<const InputError*>(&e)) throw;
    const std::string what = e.what();
    if (what.find("locked") != std::string::npos || what.find("busy") != std::string::npos) {
      throw InputError(path +
                       ": the results store is locked by another process (a sweep still "
                       "running on it, or an open sqlite3 session); try again when it is done");
    }
    throw InputError(path + ": not a dsloc sweep store (" + what + ")");
  }
  return s;
}

SweepStore::SweepStore(SweepStore&& o) noexcept
    : db_(o.db_), path_(std::move(o.path_)), meta_(std::move(o.meta_)) {
  o.db_ = nullptr;
}

SweepStore::~SweepStore() {
  if (db_) sqlite3_close(db_);
}

void SweepStore::Exec(const std::string& sql) const {
  char* err = nullptr;
  if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &err) != SQLITE_OK) {
    const std::string msg = err ? err : "error";
    sqlite3_free(err);
    throw std::runtime_error("sqlite: " + msg);
  }
}

std::optional<SweepMeta> SweepStore::Meta() const { return meta_; }

void SweepStore::Bind(const SweepMeta& meta) {
  if (meta_) {
    if (meta_->spec_hash != meta.spec_hash) {
      throw InputError(path_ + ": holds results of another sweep spec (" + meta_->spec_file +
                       ", hash " + meta_->spec_hash + "; this spec's hash is " + meta.spec_hash +
                       ")");
    }
    return;
  }
  std::string columns;
  for (const auto& p : meta.parameters) columns += ", " + Quote("p." + p) + " REAL";
  for (const auto& m : meta.metrics) columns += ", " + Quote("m." + m) + " REAL";
  Exec("BEGIN IMMEDIATE");
  try {
    Exec(
        "CREATE TABLE sweep(spec_hash TEXT PRIMARY KEY, spec_file TEXT NOT NULL, "
        "parameters TEXT NOT NULL, metrics TEXT NOT NULL, jobs INTEGER NOT NULL)");
    Exec(
        "CREATE TABLE jobs(spec_hash TEXT NOT NULL, job_id INTEGER NOT NULL, scenario TEXT NOT "
        "NULL, seed INTEGER NOT NULL, params TEXT NOT NULL, pass INTEGER NOT NULL, trace_hash "
        "TEXT NOT NULL, wall_seconds REAL NOT NULL" +
        columns + ", UNIQUE(spec_hash, job_id))");
    Exec(
        "CREATE TABLE checks(spec_hash TEXT NOT NULL, job_id INTEGER NOT NULL, idx INTEGER NOT "
        "NULL, name TEXT NOT NULL, pass INTEGER NOT NULL, detail TEXT NOT NULL, "
        "UNIQUE(spec_hash, job_id, idx))");
    CreateExtraTables();
    Statement ins(db_, "INSERT INTO sweep VALUES (?, ?, ?, ?, ?)");
    ins.Text(1, meta.spec_hash);
    ins.Text(2, meta.spec_file);
    ins.Text(3, Join(meta.parameters));
    ins.Text(4, Join(meta.metrics));
    ins.Int(5, meta.jobs);
    ins.Step();
    WriteInfo(meta);
    Exec("COMMIT");
  } catch (...) {
    Exec("ROLLBACK");
    throw;
  }
  meta_ = meta;
}

std::set<std::int64_t> SweepStore::FinishedJobs() const {
  std::set<std::int64_t> out;
  if (!meta_) return out;
  Statement q(db_, "SELECT job_id FROM jobs WHERE spec_hash = ?");
  q.Text(1, meta_->spec_hash);
  while (q.Step()) out.insert(q.ColInt(0));
  return out;
}

bool SweepStore::InsertLocked(const SweepRow& row) {
  const SweepMeta& m = *meta_;
  std::string cols = "spec_hash, job_id, scenario, seed, params, pass, trace_hash, wall_seconds";
  std::string marks = "?, ?, ?, ?, ?, ?, ?, ?";
  for (const auto& p : m.parameters) cols += ", " + Quote("p." + p), marks += ", ?";
  for (const auto& x : m.metrics) cols += ", " + Quote("m." + x), marks += ", ?";
  Statement ins(db_, "INSERT OR IGNORE INTO jobs(" + cols + ") VALUES (" + marks + ")");
  ins.Text(1, m.spec_hash);
  ins.Int(2, row.job_id);
  ins.Text(3, row.scenario);
  ins.Int(4, static_cast<std::int64_t>(row.seed));
  ins.Text(5, PointJson(row.params));
  ins.Int(6, row.pass ? 1 : 0);
  ins.Text(7, row.trace_hash);
  ins.Real(8, row.wall_seconds);
  int i = 9;
  for (const auto& p : m.parameters) {
    std::optional<double> v;
    for (const auto& [name, value] : row.params) {
      if (name == p) v = value;
    }
    ins.Real(i++, v);
  }
  for (std::size_t k = 0; k < m.metrics.size(); ++k) {
    ins.Real(i++, k < row.metrics.size() ? row.metrics[k] : std::nullopt);
  }
  ins.Step();
  if (sqlite3_changes(db_) == 0) return false;
  for (std::size_t k = 0; k < row.checks.size(); ++k) {
    Statement c(db_, "INSERT INTO checks VALUES (?, ?, ?, ?, ?, ?)");
    c.Text(1, m.spec_hash);
    c.Int(2, row.job_id);
    c.Int(3, static_cast<std::int64_t>(k));
    c.Text(4, row.checks[k].name);
    c.Int(5, row.checks[k].pass ? 1 : 0);
    c.Text(6, row.checks[k].detail);
    c.Step();
  }
  return true;
}

bool SweepStore::Insert(const SweepRow& row) { return InsertAll({row}) == 1; }

int SweepStore::InsertAll(const std::vector<SweepRow>& rows) {
  if (!meta_) throw std::logic_error("SweepStore::Insert before Bind");
  Exec("BEGIN IMMEDIATE");
  int added = 0;
  try {
    for (const auto& r : rows) added += InsertLocked(r) ? 1 : 0;
    Exec("COMMIT");
  } catch (...) {
    Exec("ROLLBACK");
    throw;
  }
  return added;
}

std::vector<SweepRow> SweepStore::Rows() const {
  std::vector<SweepRow> rows;
  if (!meta_) return rows;
  const SweepMeta& m = *meta_;
  std::string cols = "job_id, scenario, seed, pass, trace_hash, wall_seconds";
  for (const auto& p : m.parameters) cols += ", " + Quote("p." + p);
  for (const auto& x : m.metrics) cols += ", " + Quote("m." + x);
  Statement q(db_, "SELECT " + cols + " FROM jobs WHERE spec_hash = ? ORDER BY job_id");
  q.Text(1, m.spec_hash);
  while (q.Step()) {
    SweepRow r;
    r.job_id = q.ColInt(0);
    r.scenario = q.ColText(1);
    r.seed = static_cast<std::uint64_t>(q.ColInt(2));
    r.pass = q.ColInt(3) != 0;
    r.trace_hash = q.ColText(4);
    r.wall_seconds = q.ColReal(5).value_or(0.0);
    int i = 6;
    for (const auto& p : m.parameters) {
      const auto v = q.ColReal(i++);
      if (v) r.params.emplace_back(p, *v);
    }
    for (std::size_t k = 0; k < m.metrics.size(); ++k) r.metrics.push_back(q.ColReal(i++));
    rows.push_back(r);
  }
  Statement c(db_,
              "SELECT job_id, name, pass, detail FROM checks WHERE spec_hash = ? "
              "ORDER BY job_id, idx");
  c.Text(1, m.spec_hash);
  std::size_t at = 0;
  while (c.Step()) {
    const std::int64_t id = c.ColInt(0);
    while (at < rows.size() && rows[at].job_id < id) ++at;
    if (at < rows.size() && rows[at].job_id == id) {
      rows[at].checks.push_back({c.ColText(1), c.ColInt(2) != 0, c.ColText(3)});
    }
  }
  return rows;
}

std::string RowText(const SweepRow& r) {
  std::string s = std::to_string(r.job_id) + "\t" + r.scenario + "\t" + std::to_string(r.seed) +
                  "\t" + PointJson(r.params) + "\t" + (r.pass ? "pass" : "fail") + "\t" +
                  r.trace_hash;
  for (const auto& v : r.metrics) s += "\t" + (v ? Num(*v) : std::string("null"));
  for (const auto& c : r.checks) {
    s += "\t" + std::string(c.pass ? "PASS " : "FAIL ") + c.name + ": " + c.detail;
  }
  return s;
}

}  // namespace dsloc
