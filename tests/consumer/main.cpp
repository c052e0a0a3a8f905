// SPDX-License-Identifier: BSD-3-Clause
// Decides whether a 12-module chain embeds in a 200-module polycube tree (both from the catalogue's generators)
// and checks the witness with the independent checker: exit 0 when the installed library answers yes with a witness
// the checker accepts, 1 otherwise.
#include <cstdio>

#include "mrs/embedding/embed.hpp"
#include "mrs/graph/catalogue.hpp"
#include "mrs/proofs/embedding_witness.hpp"
#include "mrs/version.hpp"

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
  return check.ok ? 0 : 1;
}
