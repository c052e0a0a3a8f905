// SPDX-License-Identifier: BSD-3-Clause
// `mrs embed SUB SUPER [--algorithm ...] [--ts PCT] [--seed N] [--time-limit S] [--json]` (docs/cli.md): does SUB embed
// in SUPER? Exit code 0 yes, 1 no, 2 input error, 3 undecided. Every yes printed here has been accepted by
// proofs::check_embedding inside embedding::decide(), every certified no by proofs::check_no_embedding. `mrs embed SUB
// SUPER --verify ANSWER.json` re-checks a saved --json answer with proofs/ alone (no embedding code runs): exit 0 when
// it holds, 1 when it does not, with the reason on one line; 2 for bad input.
#if defined(MRS_HAVE_EMBEDDING)

#include <fmt/format.h>

#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "mrs/core/atomic_file.hpp"
#include "mrs/core/error.hpp"
#include "mrs/core/json_reader.hpp"
#include "mrs/embedding/embed.hpp"
#include "mrs/embedding/json.hpp"
#include "mrs/graph/io.hpp"
#include "mrs/proofs/answer_json.hpp"
#include "options.hpp"
#include "registry.hpp"

namespace {

using mrs::embedding::Answer;

struct EmbedOptions {
  std::string sub;
  std::string super;
  std::string algorithm = "auto";
  double ts = 10.0;
  std::uint64_t seed = 1;
  std::optional<double> time_limit;
  std::uint64_t memory_limit_mib = 1024;
  bool stop_after_candidates = false;
  bool json = false;
  std::string verify;
};

/// --verify: the saved answer against the two designs, by proofs/ alone.
int verify_saved_answer(const mrs::graph::Design& sub, const mrs::graph::Design& super, const std::string& path) {
  const std::string source = mrs::source_name(path);
  const nlohmann::json document = mrs::parse_json(mrs::read_file(path), source);
  const mrs::proofs::SavedAnswer answer =
      mrs::proofs::saved_answer_from_json(mrs::JsonCursor(document, source), sub, super);
  const mrs::proofs::CheckResult check = mrs::proofs::check_saved_answer(sub, super, answer);
  const std::string what =
      !answer.embeds ? "undecided answer"
      : *answer.embeds
          ? "yes witness"
          : "no certificate (" +
                (answer.certificate ? mrs::proofs::kind_name(*answer.certificate) : std::string("none")) + ")";
  if (check.ok) {
    fmt::print("holds: the {} of {} is accepted by proofs/\n", what, source);
    return static_cast<int>(mrs::ExitCode::success);
  }
  fmt::print("does not hold: {}\n", check.reason);
  return static_cast<int>(mrs::ExitCode::no);
}

void print_text(const mrs::graph::Design& sub, const mrs::graph::Design& super, const mrs::embedding::EmbedResult& r) {
  const std::string verdict = r.answer == Answer::yes ? "yes" : r.answer == Answer::no ? "no" : "undecided";
  fmt::print("{}: '{}' ({} modules) {} '{}' ({} modules)\n", verdict, sub.name(), sub.module_count(),
             r.answer == Answer::yes  ? "embeds in"
             : r.answer == Answer::no ? "does not embed in"
                                      : "may or may not embed in",
             super.name(), super.module_count());
  fmt::print("algorithm   {}\n", mrs::embedding::to_string(r.algorithm));
  fmt::print("stage       {}\n", mrs::embedding::to_string(r.stage));
  if (!r.note.empty()) fmt::print("note        {}\n", r.note);
  fmt::print("work        {} iterations, {} messages, energy {:.1f}, {:.4f} s\n", r.stats.iterations, r.stats.messages,
             r.stats.energy, r.stats.seconds);
  if (const auto& f = r.stats.fset) {
    fmt::print(
        "stage 1     samples of {} modules, training trees of {} and {} modules, {} messages, {:.4f} s: "
        "{} candidate roots\n",
        f->sample, f->training_sub_modules, f->training_super_modules, f->training_messages, f->training_seconds,
        f->candidates);
    fmt::print("stage 2     {} rootings, {} messages, {:.4f} s; first candidate {}\n", f->formation_iterations,
               f->formation_messages, f->formation_seconds,
               f->first_candidate_succeeded ? "succeeded" : "did not succeed");
  }
  if (!r.exact) fmt::print("exact       no (stopped after stage 1's candidates)\n");
  if (r.answer == Answer::no) {
    if (r.certificate) {
      fmt::print("certified   {} (proofs::check_no_embedding on the input designs; --json prints it)\n",
                 mrs::proofs::kind_name(*r.certificate));
    } else {
      fmt::print("certified   no: {}\n", r.certificate_missing);
    }
  }
  if (!r.witness) return;
  fmt::print("verified    yes (proofs::check_embedding on the input designs)\n");
  fmt::print("mapping     sub -> super\n");
  for (std::size_t i = 0; i < r.witness->image.size(); ++i) {
    fmt::print("  {} -> {}\n", sub.modules()[i].label.to_string(), super.module(r.witness->image[i]).label.to_string());
  }
  fmt::print("paths       sub link: super modules along it\n");
  for (const auto& lp : r.witness->paths) {
    std::string along;
    for (const auto v : lp.path) along += (along.empty() ? "" : " ") + super.module(v).label.to_string();
    fmt::print("  {} - {}: {}\n", sub.module(lp.sub_a).label.to_string(), sub.module(lp.sub_b).label.to_string(),
               along);
  }
}

const mrs::cli::CommandRegistrar kEmbed{
    "embed", 30, [](CLI::App& app) {
      auto options = std::make_shared<EmbedOptions>();
      auto* sub = app.add_subcommand("embed",
                                     "Decide whether SUB embeds in SUPER (labelled topological minor, thesis ch. 5); "
                                     "exit 0 yes, 1 no, 3 undecided");
      sub->add_option("sub", options->sub, "the sub-design (mrs-design-1 file, - for standard input)")->required();
      sub->add_option("super", options->super, "the super-design (mrs-design-1 file)")->required();
      // Names, choices and help come from embedding::kAlgorithms, the one table of algorithms.
      sub->add_option("--algorithm", options->algorithm,
                      "the method (default auto):\n" + mrs::name_help(mrs::embedding::kAlgorithms))
          ->check(CLI::IsMember(mrs::names_of(mrs::embedding::kAlgorithms)));
      sub->add_option("--ts", options->ts,
                      "FSET's Ts: percent of the sub-design's modules sampled from each tree (fset), of the "
                      "super-design's roots tried first (fset-uniform); default 10")
          ->check(mrs::cli::real_in(0, 100, true));
      sub->add_option("--seed", options->seed, "seed of root orders, samples and spanning trees (default 1)")
          ->check(mrs::cli::integer_in(0, mrs::cli::kMaxSeed));
      sub->add_option("--time-limit", options->time_limit, "seconds before answering undecided (default: none)")
          ->check(mrs::cli::real_in(0, 1e9));
      sub->add_option("--memory-limit", options->memory_limit_mib,
                      "MiB the tree algorithms' tables may take before answering undecided (default 1024)")
          ->check(mrs::cli::integer_in(1, 1 << 24));
      sub->add_flag(
          "--stop-after-candidates", options->stop_after_candidates,
          "fset: stop after stage 1's candidate roots (the thesis' speed/error trade-off; a no is then not exact)");
      sub->add_flag("--json", options->json, "machine-readable output");
      sub->add_option(
          "--verify", options->verify,
          "re-check a saved --json answer (a yes witness or a no certificate) with proofs/ alone instead of "
          "deciding: exit 0 when it holds, 1 when it does not (the reason on one line)");
      return mrs::cli::Handler{[options] {
        const mrs::Deadline deadline = mrs::cli::command_deadline(options->time_limit);
        mrs::cli::refuse_stdin_twice({options->sub, options->super});
        const mrs::graph::Design sub_design = mrs::graph::read_design(options->sub);
        const mrs::graph::Design super_design = mrs::graph::read_design(options->super);
        if (!options->verify.empty()) return verify_saved_answer(sub_design, super_design, options->verify);
        mrs::embedding::EmbedParams params;
        params.algorithm = *mrs::embedding::algorithm_from_string(options->algorithm);
        params.ts_percent = options->ts;
        params.seed = options->seed;
        params.deadline = deadline;  // what reading the designs took is spent
        params.table_memory_limit_bytes = options->memory_limit_mib << 20;
        params.fset_stop_after_candidates = options->stop_after_candidates;
        const mrs::embedding::EmbedResult result = mrs::embedding::decide(sub_design, super_design, params);
        if (options->json) {
          std::cout << mrs::embedding::to_json(sub_design, super_design, result).dump(2) << '\n';
        } else {
          print_text(sub_design, super_design, result);
        }
        switch (result.answer) {
          case Answer::yes:
            return static_cast<int>(mrs::ExitCode::success);
          case Answer::no:
            return static_cast<int>(mrs::ExitCode::no);
          case Answer::undecided:
            return static_cast<int>(mrs::ExitCode::undecided);
        }
        return static_cast<int>(mrs::ExitCode::undecided);
      }};
    }};

}  // namespace

#endif  // MRS_HAVE_EMBEDDING
