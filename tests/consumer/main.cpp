// SPDX-License-Identifier: BSD-3-Clause
// Decides whether a 12-module chain embeds in a 200-module polycube tree (both from the catalogue's generators)
// and checks the witness with the independent checker, then runs one oracle-embed campaign job (mrs::campaign
// against the brute-force oracle of mrs::proofs): exit 0 when the installed library answers yes with a witness
// the checker accepts and the job agrees with the oracle, 1 otherwise.
#include <cstdio>
#include <string>

#include <nlohmann/json.hpp>

#include "mrs/campaign/campaign.hpp"
#include "mrs/campaign/run.hpp"
#include "mrs/embedding/embed.hpp"
#include "mrs/graph/catalogue.hpp"
#include "mrs/proofs/embedding_witness.hpp"
#include "mrs/version.hpp"

namespace {

bool oracle_job_agrees() {
  const auto campaign = mrs::campaign::parse_campaign(
      R"({"format": "mrs-campaign-1", "name": "consumer", "kind": "oracle-embed", "params": {"cases": 20}})",
      "consumer");
  const auto line = nlohmann::json::parse(mrs::campaign::run_job(campaign, campaign.jobs.at(0), {}));
  std::printf("consumer: oracle-embed job of 20 cases: %s\n", line.at("answer").dump().c_str());
  return line.at("answer") == "agree" && line.at("counters").at("cases") == 20;
}

}  // namespace

int main() {
  const mrs::graph::Design sub = mrs::graph::make_design("chain", 12);
  const mrs::graph::Design super = mrs::graph::make_design("polycube-tree", 200, 3);
  const mrs::embedding::EmbedResult result = mrs::embedding::decide(sub, super);
  if (result.answer != mrs::embedding::Answer::yes || !result.witness) {
    std::printf("consumer: expected a yes with a witness from mrs %s\n", mrs::kVersion);
    return 1;
  }
  const auto check = mrs::proofs::check_embedding(sub, super, *result.witness);
  std::printf("consumer: mrs %s says a 12-chain embeds in a 200-module polycube tree; witness %s\n", mrs::kVersion,
              check.ok ? "accepted" : check.reason.c_str());
  return check.ok && oracle_job_agrees() ? 0 : 1;
}
