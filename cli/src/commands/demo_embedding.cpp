// SPDX-License-Identifier: BSD-3-Clause
// Demo section "embedding" (thesis ch. 5): the M-TRAN scenario. Which of chair, wall and stroller embeds in which — on
// the full lattice designs (exact search under a time limit, sound answers only) and, as the thesis does it, with the
// sub-design taken as a spanning tree (SET on spanning trees of the super-design: a yes there is a yes for the real
// super-design). Then SET, naive SET, FSET and ranked FSET side by side on a tree pair, and a picture of one checked
// mapping.
#if defined(MRS_HAVE_EMBEDDING)

#include <fmt/format.h>

#include <string>
#include <vector>

#include "mrs/core/atomic_file.hpp"
#include "mrs/embedding/embed.hpp"
#include "mrs/graph/algorithms.hpp"
#include "mrs/graph/catalogue.hpp"
#include "mrs/render/svg.hpp"
#include "registry.hpp"

namespace {

using mrs::embedding::Algorithm;
using mrs::embedding::Answer;
using mrs::embedding::EmbedParams;
using mrs::embedding::EmbedResult;
using mrs::graph::Design;

std::string cell(const EmbedResult& r) {
  // The stage that decided (placement, monomorphism, stretch, spanning, exact, necessary, ...) follows the answer.
  const std::string stage = " (" + mrs::embedding::to_string(r.stage) + ")";
  switch (r.answer) {
    case Answer::yes:
      return "**yes**" + stage;
    case Answer::no:
      return "no" + stage;
    case Answer::undecided:
      return "undecided" + stage;
  }
  return "undecided";
}

/// The super-design with the images of the sub-design's modules and the interiors of their paths highlighted.
std::string mapping_svg(const Design& super, const EmbedResult& r, const std::string& title) {
  mrs::render::RenderOptions options;
  options.title = title;
  for (const auto id : r.witness->image) options.highlight.push_back(id);
  for (const auto& lp : r.witness->paths) {
    for (std::size_t k = 1; k + 1 < lp.path.size(); ++k) options.highlight.push_back(lp.path[k]);
  }
  return mrs::render::render_svg(super, options);
}

// The designs of the section: each kind small (the rows) and large (the columns), and the time limit per decision.
struct EmbeddingSetup {
  std::size_t sub_modules = 0;
  std::size_t super_modules = 0;
  double limit = 0;
  std::vector<std::string> kinds;
  std::vector<Design> small;
  std::vector<Design> large;
};

EmbeddingSetup embedding_setup(bool quick) {
  EmbeddingSetup s;
  s.sub_modules = quick ? 20 : 40;
  s.super_modules = quick ? 60 : 120;
  s.limit = quick ? 0.5 : 3.0;
  s.kinds = {"mtran-chair", "wall", "stroller"};
  for (const auto& kind : s.kinds) {
    s.small.push_back(mrs::graph::make_design(kind, s.sub_modules));
    s.large.push_back(mrs::graph::make_design(kind, s.super_modules));
  }
  return s;
}

// The full / tree table (every small kind in every large kind), then a picture of one checked mapping, written to
// the demo's output folder.
std::string full_and_tree_table(const EmbeddingSetup& s, const mrs::cli::DemoContext& context) {
  std::string md = fmt::format(
      "## Embedding (thesis chapter 5, M-TRAN scenario)\n\n"
      "Does the {}-module design in the row embed in the {}-module design in the column (functions kept, links "
      "as disjoint paths)? *Full*: the lattice designs themselves, `auto` (necessary conditions, rigid placement, "
      "monomorphism, stretched placement, topological search, then exact search, one {} s limit; the stage that "
      "decided is in brackets; "
      "undecided means the limit was hit, never a guess). *Tree*: the row design's breadth-first spanning tree, as "
      "in the thesis, decided by SET on random spanning trees of the column design and then exact search. Every "
      "yes is "
      "checked by `proofs::check_embedding` against the original designs.\n\n"
      "| sub ↓ in super → | {} | {} | {} |\n|---|---|---|---|\n",
      s.sub_modules, s.super_modules, s.limit, s.kinds[0], s.kinds[1], s.kinds[2]);

  std::optional<std::pair<std::size_t, std::size_t>> shown;
  EmbedResult shown_result;
  for (std::size_t a = 0; a < s.kinds.size(); ++a) {
    md += "| " + s.kinds[a] + " |";
    const Design tree = mrs::graph::bfs_spanning_tree(s.small[a], mrs::graph::ModuleId{0});
    for (std::size_t b = 0; b < s.kinds.size(); ++b) {
      EmbedParams p;
      p.deadline = mrs::Deadline::after(s.limit);
      const EmbedResult full = mrs::embedding::decide(s.small[a], s.large[b], p);
      p.deadline = mrs::Deadline::after(s.limit);
      const EmbedResult as_tree = mrs::embedding::decide(tree, s.large[b], p);
      fmt::print("   {:<11} ({:>3}) in {:<11} ({:>3}): full {:<9} tree {:<9} ({:.2f} s)\n", s.kinds[a], s.sub_modules,
                 s.kinds[b], s.super_modules, mrs::embedding::to_string(full.answer),
                 mrs::embedding::to_string(as_tree.answer), full.stats.seconds + as_tree.stats.seconds);
      md += fmt::format(" full {} / tree {} |", cell(full), cell(as_tree));
      if (!shown && as_tree.answer == Answer::yes) {
        shown = std::make_pair(a, b);
        shown_result = as_tree;
      }
      if (full.answer == Answer::yes && (!shown || shown_result.witness->paths.size() < full.witness->paths.size())) {
        shown = std::make_pair(a, b);
        shown_result = full;
      }
    }
    md += "\n";
  }
  md += "\n";

  if (shown) {
    const auto [a, b] = *shown;
    const std::string file = fmt::format("embedding-{}-in-{}.svg", s.kinds[a], s.kinds[b]);
    const std::string title = fmt::format("{} ({} modules) in {} ({}): images and path interiors highlighted",
                                          s.kinds[a], s.sub_modules, s.kinds[b], s.super_modules);
    mrs::write_file_atomically((context.output_dir / file).string(), mapping_svg(s.large[b], shown_result, title));
    std::size_t stretched = 0;
    for (const auto& lp : shown_result.witness->paths) stretched += lp.path.size() > 2 ? 1 : 0;
    md += fmt::format("![{}]({})\n\nOne checked mapping: {} of its {} links run along longer paths of the {}.\n\n",
                      title, file, stretched, shown_result.witness->paths.size(), s.kinds[b]);
  }

  return md;
}

// SET, naive SET, FSET (Ts 5..20 %) and ranked FSET on one tree pair: the wall's spanning tree into a random
// spanning tree of the large stroller, or else of the large wall (the first of a few seeds on which it embeds, so
// that the rooted variants show how soon they find a good root).
std::string tree_algorithms_table(const EmbeddingSetup& s) {
  std::string md;
  const Design sub_tree = mrs::graph::bfs_spanning_tree(s.small[1], mrs::graph::ModuleId{0});
  std::size_t super_kind = 2;
  Design super_tree = mrs::graph::random_spanning_tree(s.large[2], 1);
  bool found = false;
  for (const std::size_t b : {std::size_t{2}, std::size_t{1}}) {
    for (std::uint64_t seed = 1; seed <= 16 && !found; ++seed) {
      Design candidate = mrs::graph::random_spanning_tree(s.large[b], seed);
      EmbedParams p;
      p.algorithm = Algorithm::set;
      if (mrs::embedding::decide(sub_tree, candidate, p).answer == Answer::yes) {
        super_tree = std::move(candidate);
        super_kind = b;
        found = true;
      }
    }
  }
  md += fmt::format(
      "Tree algorithms on one pair: {}'s spanning tree ({} modules) into a random spanning tree of "
      "the {} ({} modules); the cost model (a message is one table value on one directed "
      "link; energy = 0.2 per message + 0.8 per embedded module).\n\n"
      "| algorithm | answer | rootings | messages | energy | seconds |\n|---|---|---|---|---|---|\n",
      s.kinds[1], sub_tree.module_count(), s.kinds[super_kind], super_tree.module_count());
  struct Row {
    Algorithm algorithm;
    double ts;
  };
  for (const Row row :
       {Row{Algorithm::set, 10}, Row{Algorithm::set_naive, 10}, Row{Algorithm::fset, 5}, Row{Algorithm::fset, 10},
        Row{Algorithm::fset, 15}, Row{Algorithm::fset, 20}, Row{Algorithm::fset_ranked, 10}}) {
    EmbedParams p;
    p.algorithm = row.algorithm;
    p.ts_percent = row.ts;
    p.necessary_conditions = false;  // show each algorithm's own work
    p.deadline = mrs::Deadline::after(s.limit * 4);
    const EmbedResult r = mrs::embedding::decide(sub_tree, super_tree, p);
    const std::string name = row.algorithm == Algorithm::fset ? fmt::format("fset (Ts {} %)", row.ts)
                                                              : mrs::embedding::to_string(row.algorithm);
    fmt::print("   {:<15} {:<9} {:>5} rootings {:>10} messages {:.4f} s\n", name, mrs::embedding::to_string(r.answer),
               r.stats.iterations, r.stats.messages, r.stats.seconds);
    md += fmt::format("| {} | {} | {} | {} | {:.1f} | {:.4f} |\n", name, mrs::embedding::to_string(r.answer),
                      r.stats.iterations, r.stats.messages, r.stats.energy, r.stats.seconds);
  }
  md += "\n";
  return md;
}

const mrs::cli::DemoRegistrar kEmbedding{
    "embedding", 30, [](mrs::cli::DemoContext& context) {
      const EmbeddingSetup setup = embedding_setup(context.quick);
      std::string md = full_and_tree_table(setup, context);
      md += tree_algorithms_table(setup);
      // The lattice family table (catalogue, planted and no-by-construction pairs beside Boost VF2) needs the
      // test-support generators and about a minute with VF2, so the demo points to the benchmark instead of computing
      // it or printing a cached copy.
      md +=
          "The lattice family table (per family: yes / no / undecided counts, median time per stage, Boost VF2 "
          "beside ours) is printed by the benchmark, not by the demo (it takes about a minute): "
          "`build/release/bench/mrs_embedding_lattice_bench` (the table goes to standard error; "
          "`embedding/README.md` shows the last measurement).\n\n";
      context.report_markdown += md;
    }};

}  // namespace

#endif  // MRS_HAVE_EMBEDDING
