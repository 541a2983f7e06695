// The campaign's outputs (docs/regress.md "Outputs"): JSON Lines per case, summary JSON,
// Markdown summary, JUnit XML, and the HTML page.
#pragma once

#include <cstdint>
#include <map>
#include <ostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bdda/regress/case.h"
#include "bdda/regress/check.h"
#include "bdda/report/document.h"

namespace bdda::regress {

struct CaseRecord {
  Case c;
  std::map<std::string, Verdict> paths;  // by path name
  std::string case_file;                 // relative to the output directory; empty: passed
  std::string shrunk_file;
  bool pass() const;
};

nlohmann::json to_json(const CaseRecord& r);

struct CampaignInfo {
  std::uint64_t seed = 1;
  std::uint64_t count = 0;
  std::uint64_t shard = 0, shards = 1;
  std::vector<std::string> paths;
  double wall_seconds = 0;
  bool stopped_by_time_budget = false;
  nlohmann::json coverage = nlohmann::json::object();
};

nlohmann::json summary_json(const CampaignInfo& info, const std::vector<CaseRecord>& records);
void write_markdown(std::ostream& out, const nlohmann::json& summary,
                    const std::vector<CaseRecord>& records);
void write_junit(std::ostream& out, const CampaignInfo& info,
                 const std::vector<CaseRecord>& records);

// The campaign as a report Document (bdda/report/document.h): the verdict per path, each
// failure with its first divergence and links to its saved case files, coverage, and the
// firmware mutation table when `mutations` (mutations.json's object) is not null. The HTML page
// summary.html is this document; summary.md stays the Markdown above.
report::Document summary_document(const nlohmann::json& summary,
                                  const std::vector<CaseRecord>& records,
                                  const nlohmann::json& mutations = nullptr);
// Adds the mutation table of mutations.json's object to doc.
void add_mutations(report::Document& doc, const nlohmann::json& mutations);

}  // namespace bdda::regress
