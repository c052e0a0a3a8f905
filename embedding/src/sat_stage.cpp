// SPDX-License-Identifier: BSD-3-Clause
// The SAT stage: CaDiCaL on sat_encoding.hpp's CNF, its DRAT proof kept in memory for the clausal certificate.
#include "sat_stage.hpp"

#include <cadical.hpp>

#include <algorithm>
#include <climits>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>

#include "sat_encoding.hpp"

namespace mrs::embedding::detail {
namespace {

using graph::ModuleId;

/// Stops CaDiCaL at the stage's deadline.
class DeadlineTerminator : public CaDiCaL::Terminator {
 public:
  explicit DeadlineTerminator(const StageLimits& limits) : limits_(limits) {}
  bool terminate() override { return limits_.past_deadline(); }

 private:
  const StageLimits& limits_;
};

/// The proof CaDiCaL writes, in memory (open_memstream: the buffer grows as the solver writes).
class ProofBuffer {
 public:
  ProofBuffer() : file_(open_memstream(&data_, &size_)) {}
  ProofBuffer(const ProofBuffer&) = delete;
  ProofBuffer& operator=(const ProofBuffer&) = delete;
  ~ProofBuffer() {
    if (file_ != nullptr) std::fclose(file_);
    std::free(data_);
  }
  [[nodiscard]] FILE* file() const { return file_; }
  /// The bytes written so far (closes the stream).
  std::string take() {
    if (file_ != nullptr) std::fclose(file_);
    file_ = nullptr;
    return data_ == nullptr ? std::string{} : std::string(data_, size_);
  }

 private:
  char* data_ = nullptr;
  std::size_t size_ = 0;
  FILE* file_ = nullptr;
};

/// The embedding a model gives: each u's true x, each link's steps followed from h(s) to h(t) (cycles of p
/// modules, which the flow allows, are never entered from the path).
proofs::EmbeddingWitness decode(const graph::Design& sub, const graph::Design& super, const SatEncoding& cnf,
                                CaDiCaL::Solver& solver) {
  proofs::EmbeddingWitness w;
  const std::size_t n2 = cnf.super_modules;
  w.image.assign(cnf.sub_modules, ModuleId{0});
  for (std::size_t u = 0; u < cnf.sub_modules; ++u)
    for (std::size_t v = 0; v < n2; ++v)
      if (const int x = cnf.x[u * n2 + v]; x != 0 && solver.val(x) > 0)
        w.image[u] = ModuleId{static_cast<std::uint32_t>(v)};
  for (const SatEncoding::Arc& arc : cnf.arcs) {
    proofs::LinkPath path{arc.s, arc.t, {w.image[arc.s.index()]}};
    // Each step leaves the module it reaches; at most |M2| steps on a simple path.
    for (std::size_t guard = 0; path.path.back() != w.image[arc.t.index()] && guard < n2; ++guard) {
      const std::size_t v = path.path.back().index();
      const auto nb = super.neighbours(path.path.back());
      for (std::size_t k = 0; k < nb.size(); ++k) {
        if (const int e = arc.step[cnf.offset[v] + k]; e != 0 && solver.val(e) > 0) {
          path.path.push_back(nb[k]);
          break;
        }
      }
    }
    w.paths.push_back(std::move(path));
  }
  (void)sub;
  return w;
}

}  // namespace

StageOutcome sat_stage(const graph::Design& sub, const graph::Design& super, const StageLimits& limits,
                       std::uint64_t conflict_limit, std::uint64_t step_limit) {
  StageOutcome out;
  out.stage = Stage::sat;
  if (sat_step_bound(sub, super) > step_limit) {
    out.note = "the encoding would exceed " + std::to_string(step_limit) + " step variables";
    return out;
  }
  const SatEncoding cnf = encode_embedding(sub, super);
  ProofBuffer proof;
  CaDiCaL::Solver solver;
  solver.set("quiet", 1);
  if (proof.file() == nullptr || !solver.trace_proof(proof.file(), "memory")) {
    out.note = "no proof buffer";
    return out;
  }
  for (const int lit : cnf.clauses) solver.add(lit);
  solver.limit("conflicts", static_cast<int>(std::min<std::uint64_t>(conflict_limit, INT_MAX)));
  DeadlineTerminator terminator(limits);
  solver.connect_terminator(&terminator);
  const int result = solver.solve();
  solver.disconnect_terminator();
  const std::string size = std::to_string(cnf.variables) + " variables, " + std::to_string(cnf.clause_count) +
                           " clauses, at most " + std::to_string(conflict_limit) + " conflicts";
  if (result == 10) {
    out.answer = Answer::yes;
    out.witness = decode(sub, super, cnf, solver);
    out.note = "a model of the embedding CNF (" + size + ")";
  } else if (result == 20) {
    solver.flush_proof_trace();
    solver.close_proof_trace();
    out.answer = Answer::no;
    out.certificate = proofs::NoCertificate{proofs::ClausalCertificate{proof.take()}};
    out.note = "the embedding CNF is unsatisfiable (" + size + ")";
  } else {
    out.note = "undecided at the conflict limit or the deadline (" + size + ")";
  }
  return out;
}

}  // namespace mrs::embedding::detail
