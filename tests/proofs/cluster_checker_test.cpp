// SPDX-License-Identifier: BSD-3-Clause
// The cluster checker on hand-made certificates: one good certificate and one defect per rule.
#include <gtest/gtest.h>

#include "mrs/graph/design.hpp"
#include "mrs/graph/generators.hpp"
#include "mrs/proofs/cluster_checker.hpp"

namespace {

using mrs::graph::ModuleId;
using mrs::proofs::ClusterCertificate;

ModuleId m(std::uint32_t v) { return ModuleId{v}; }

// A chain 0-1-2-3-4-5-6 with cliques 1 and 5: modules 0..3 belong to 1 (3 is 2 hops from 1 and from 5: the tie
// goes to the clique with more energy, 1), modules 4..6 to 5.
struct Chain {
  mrs::graph::Design design = mrs::graph::chain(7);
  ClusterCertificate good() const {
    ClusterCertificate c;
    c.cliques = {m(1), m(5)};
    c.cluster_of = {0, 0, 0, 0, 1, 1, 1};
    c.inter_tree = {m(1), {{m(2), m(1)}, {m(3), m(2)}, {m(4), m(3)}, {m(5), m(4)}}};
    c.intra_trees = {{m(1), {{m(0), m(1)}, {m(2), m(1)}, {m(3), m(2)}}}, {m(5), {{m(4), m(5)}, {m(6), m(5)}}}};
    c.energies = std::vector<double>{1, 9, 1, 1, 1, 5, 1};
    c.label_rank = std::vector<std::uint32_t>{0, 1, 2, 3, 4, 5, 6};
    return c;
  }
};

TEST(ClusterChecker, AcceptsAGoodCertificate) {
  Chain chain;
  const auto result = mrs::proofs::check_clusters(chain.design, chain.good());
  EXPECT_TRUE(result.ok) << result.reason;
}

TEST(ClusterChecker, RejectsAModuleInNoCluster) {
  Chain chain;
  auto c = chain.good();
  c.cluster_of[6] = 2;
  EXPECT_FALSE(mrs::proofs::check_clusters(chain.design, c).ok);
}

TEST(ClusterChecker, RejectsAModuleAtAFartherClique) {
  Chain chain;
  auto c = chain.good();
  c.cluster_of[4] = 0;  // 4 is 3 hops from clique 1 but 1 hop from clique 5
  c.intra_trees[0].child_parent.push_back({m(4), m(3)});
  c.intra_trees[1].child_parent = {{m(6), m(5)}};
  const auto result = mrs::proofs::check_clusters(chain.design, c);
  EXPECT_FALSE(result.ok);
  EXPECT_NE(result.reason.find("hops from its clique"), std::string::npos) << result.reason;
}

TEST(ClusterChecker, RejectsATieWonByTheWeakerClique) {
  Chain chain;
  auto c = chain.good();
  c.cluster_of[3] = 1;
  c.intra_trees[0].child_parent = {{m(0), m(1)}, {m(2), m(1)}};
  c.intra_trees[1].child_parent.push_back({m(3), m(4)});
  const auto result = mrs::proofs::check_clusters(chain.design, c);
  EXPECT_FALSE(result.ok);
  EXPECT_NE(result.reason.find("tie rule"), std::string::npos) << result.reason;
  c.energies.reset();  // without energies only distances are checked, and 3 is equally near to both
  EXPECT_TRUE(mrs::proofs::check_clusters(chain.design, c).ok);
}

TEST(ClusterChecker, RejectsATreeLinkThatIsNotALink) {
  Chain chain;
  auto c = chain.good();
  c.intra_trees[0].child_parent[2] = {m(3), m(1)};
  EXPECT_FALSE(mrs::proofs::check_clusters(chain.design, c).ok);
}

TEST(ClusterChecker, RejectsAnIntraTreeThatMissesAClusterModule) {
  Chain chain;
  auto c = chain.good();
  c.intra_trees[1].child_parent.pop_back();
  const auto result = mrs::proofs::check_clusters(chain.design, c);
  EXPECT_FALSE(result.ok);
  EXPECT_NE(result.reason.find("not in the tree"), std::string::npos) << result.reason;
}

TEST(ClusterChecker, RejectsACycleInATree) {
  std::vector<mrs::graph::Module> modules(4);
  for (std::uint64_t i = 0; i < 4; ++i) modules[i].label = mrs::graph::ModuleLabel(i);
  const auto design =
      mrs::graph::Design::with_links("ring", modules, {{m(0), m(1)}, {m(1), m(2)}, {m(2), m(3)}, {m(0), m(3)}});
  ClusterCertificate c;
  c.cliques = {m(0)};
  c.cluster_of = {0, 0, 0, 0};
  c.inter_tree = {m(0), {}};
  c.intra_trees = {{m(0), {{m(1), m(2)}, {m(2), m(3)}, {m(3), m(2)}}}};
  EXPECT_FALSE(mrs::proofs::check_clusters(design, c).ok);
  c.intra_trees = {{m(0), {{m(1), m(2)}, {m(2), m(3)}, {m(3), m(0)}}}};
  EXPECT_TRUE(mrs::proofs::check_clusters(design, c).ok);
}

TEST(ClusterChecker, RejectsAnInterTreeDepthThatIsNotTheHopDistance) {
  // A 2x2 square 0-1, 0-2, 1-3, 2-3 plus a tail 3-4: the path 0-1-3-2 reaches 2 at depth 3, but 2 is 1 hop away.
  std::vector<mrs::graph::Module> modules(5);
  for (std::uint64_t i = 0; i < 5; ++i) modules[i].label = mrs::graph::ModuleLabel(i);
  const auto design = mrs::graph::Design::with_links(
      "square", modules, {{m(0), m(1)}, {m(0), m(2)}, {m(1), m(3)}, {m(2), m(3)}, {m(3), m(4)}});
  ClusterCertificate c;
  c.cliques = {m(0), m(2)};
  c.cluster_of = {0, 0, 1, 0, 1};
  c.intra_trees = {{m(0), {{m(1), m(0)}, {m(3), m(1)}}}, {m(2), {{m(4), m(3)}}}};
  c.inter_tree = {m(0), {{m(1), m(0)}, {m(3), m(1)}, {m(2), m(3)}}};
  // 3 is 2 hops from both cliques; 4 is 3 hops from 0 and 2 from 2; the intra tree of 2 misuses 3 (other cluster).
  auto result = mrs::proofs::check_clusters(design, c);
  EXPECT_FALSE(result.ok);
  c.intra_trees[1] = {m(2), {{m(4), m(3)}}};
  c.cluster_of = {0, 0, 1, 1, 1};
  c.intra_trees = {{m(0), {{m(1), m(0)}}}, {m(2), {{m(3), m(2)}, {m(4), m(3)}}}};
  result = mrs::proofs::check_clusters(design, c);
  EXPECT_FALSE(result.ok);
  EXPECT_NE(result.reason.find("depth 3"), std::string::npos) << result.reason;
  c.inter_tree = {m(0), {{m(2), m(0)}}};
  result = mrs::proofs::check_clusters(design, c);
  EXPECT_TRUE(result.ok) << result.reason;
}

TEST(ClusterChecker, RejectsAnInterTreeThatMissesAClique) {
  Chain chain;
  auto c = chain.good();
  c.inter_tree.child_parent.pop_back();
  EXPECT_FALSE(mrs::proofs::check_clusters(chain.design, c).ok);
}

}  // namespace
