// Joins the results stores of one sweep's shards.
// Source: dsloc sweep schema (scenarios/sweeps/README.md).
#include "scenarios/sweep/sweep_merge.h"

#include <filesystem>
#include <map>
#include <optional>
#include <utility>

#include "core/io/input_error.h"
#include "scenarios/sweep/sweep_store.h"

namespace dsloc {

SweepMergeResult MergeSweepStores(const std::vector<std::string>& inputs, const std::string& out) {
  if (inputs.empty()) throw InputError("merge: give at least one input store");
  std::optional<SweepMeta> meta;
  std::map<std::int64_t, std::pair<std::string, SweepRow>> rows;  // by job id: (source, row)
  std::map<std::int64_t, ExtraJob> extra;                         // refinement's jobs by id
  auto add = [&](const std::string& source, const SweepStore& s) {
    for (const ExtraJob& j : s.ExtraJobs()) {
      const auto it = extra.find(j.id);
      if (it == extra.end()) {
        extra.emplace(j.id, j);
      } else if (it->second.scenario != j.scenario || it->second.point != j.point ||
                 it->second.seed != j.seed) {
        throw InputError(source + ": refinement job " + std::to_string(j.id) +
                         " differs from another input's");
      }
    }
    for (const auto& r : s.Rows()) {
      const auto it = rows.find(r.job_id);
      if (it == rows.end()) {
        rows.emplace(r.job_id, std::make_pair(source, r));
      } else if (RowText(it->second.second) != RowText(r)) {
        throw InputError(source + ": job " + std::to_string(r.job_id) + " differs from " +
                         it->second.first + " (same spec, different result)");
      }
    }
  };
  for (const auto& in : inputs) {
    const SweepStore s = SweepStore::OpenReadOnly(in);
    const auto m = s.Meta();
    if (!m) throw InputError(in + ": empty results store (no sweep)");
    if (meta && meta->spec_hash != m->spec_hash) {
      throw InputError(in + ": spec hash " + m->spec_hash + " (" + m->spec_file +
                       ") differs from " + inputs.front() + "'s " + meta->spec_hash + " (" +
                       meta->spec_file + "): refusing to merge different sweeps");
    }
    if (!meta || (meta->spec_text.empty() && !m->spec_text.empty())) meta = m;
    add(in, s);
  }
  if (std::filesystem::exists(out)) {
    const SweepStore existing = SweepStore::OpenReadOnly(out);
    const auto m = existing.Meta();
    if (m && m->spec_hash != meta->spec_hash) {
      throw InputError(out + ": holds another sweep (spec hash " + m->spec_hash + ")");
    }
    add(out, existing);
  }
  SweepStore store = SweepStore::Open(out, true);
  store.Bind(*meta);
  std::vector<SweepRow> all;
  for (const auto& [id, v] : rows) all.push_back(v.second);
  SweepMergeResult result;
  std::vector<ExtraJob> extras;
  for (const auto& kv : extra) extras.push_back(kv.second);
  if (!extras.empty()) store.AddExtraJobs(extras);
  result.added = store.InsertAll(all);
  result.rows = all.size();
  result.jobs = meta->jobs;
  return result;
}

}  // namespace dsloc
