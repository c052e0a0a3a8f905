// SPDX-License-Identifier: BSD-3-Clause
// Fuzz target: decode bytes into two tiny designs, decide embedding with the complete search and with the
// brute-force oracle, and abort when they disagree, when the search is undecided (impossible at this size), or
// when proofs::check_embedding or the independent validator rejects a witness (the search's or the oracle's).
//
// Encoding: byte 0 -> |M1| = 1 + b % 7, byte 1 -> |M2| = 1 + b % 8; then one byte of function bits per module
// (sub modules first; bits 0..2 pick grip, sense, wheel); then the link bits of sub and super, one bit per pair
// (i < j) in order, eight pairs per byte. Missing bytes read as zero.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "../../embedding/src/exact_search.hpp"
#include "../../embedding/src/monomorphism.hpp"
#include "mrs/embedding/embed.hpp"
#include "mrs/graph/design.hpp"
#include "mrs/proofs/embedding_oracle.hpp"
#include "mrs/proofs/embedding_witness.hpp"

namespace {

class Bytes {
 public:
  Bytes(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  std::uint8_t next() { return at_ < size_ ? data_[at_++] : std::uint8_t{0}; }
  bool next_bit() {
    if (bit_ == 8) {
      byte_ = next();
      bit_ = 0;
    }
    return ((byte_ >> bit_++) & 1U) != 0;
  }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t at_ = 0;
  std::uint8_t byte_ = 0;
  int bit_ = 8;
};

const char* const kFunctions[] = {"grip", "sense", "wheel"};

std::vector<mrs::graph::Module> modules(Bytes& in, std::size_t n) {
  std::vector<mrs::graph::Module> out(n);
  for (std::size_t i = 0; i < n; ++i) {
    out[i].label = mrs::graph::ModuleLabel(std::uint64_t{i});
    const std::uint8_t bits = in.next();
    std::vector<std::string> names;
    for (int f = 0; f < 3; ++f) {
      if (((bits >> f) & 1U) != 0) names.emplace_back(kFunctions[f]);
    }
    out[i].functions = mrs::graph::FunctionSet(std::move(names));
  }
  return out;
}

mrs::graph::Design links(Bytes& in, std::vector<mrs::graph::Module> mods, const char* name) {
  std::vector<mrs::graph::Link> list;
  for (std::uint32_t i = 0; i < mods.size(); ++i) {
    for (std::uint32_t j = i + 1; j < mods.size(); ++j) {
      if (in.next_bit()) list.push_back({{i}, {j}});
    }
  }
  return mrs::graph::Design::with_links(name, std::move(mods), std::move(list));
}

[[noreturn]] void fail(const std::string& what) {
  std::fprintf(stderr, "fuzz embed: %s\n", what.c_str());
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Bytes in(data, size);
  const std::size_t n1 = 1 + in.next() % mrs::proofs::kOracleMaxSub;
  const std::size_t n2 = 1 + in.next() % mrs::proofs::kOracleMaxSuper;
  auto sub_modules = modules(in, n1);
  auto super_modules = modules(in, n2);
  const auto sub = links(in, std::move(sub_modules), "sub");
  const auto super = links(in, std::move(super_modules), "super");

  const auto out = mrs::embedding::detail::exact_search(sub, super, {});
  const auto oracle = mrs::proofs::brute_force_embedding(sub, super);
  if (out.answer == mrs::embedding::Answer::undecided) fail("undecided without limits: " + out.note);
  if ((out.answer == mrs::embedding::Answer::yes) != oracle.has_value())
    fail(std::string("search and oracle disagree; oracle says ") + (oracle ? "yes" : "no"));
  if (out.witness) {
    const auto check = mrs::proofs::check_embedding(sub, super, *out.witness);
    if (!check.ok) fail("checker rejects the search's witness: " + check.reason);
    const auto plain = mrs::proofs::plain_embedding(sub, *out.witness);
    const std::string violation = mrs::proofs::embedding_violation(sub, super, plain);
    if (!violation.empty()) fail("validator rejects the search's witness: " + violation);
  }
  if (oracle) {
    const auto check = mrs::proofs::check_embedding(sub, super, mrs::proofs::as_witness(sub, *oracle));
    if (!check.ok) fail("checker rejects the oracle's witness: " + check.reason);
  }
  // The whole pipeline of `auto` (necessary conditions, monomorphism, exact search) answers as the oracle, and a
  // monomorphism is always an embedding.
  const auto full = mrs::embedding::decide(sub, super, {});
  if (full.answer == mrs::embedding::Answer::undecided) fail("auto undecided without limits: " + full.note);
  if ((full.answer == mrs::embedding::Answer::yes) != oracle.has_value())
    fail(std::string("auto and oracle disagree; oracle says ") + (oracle ? "yes" : "no") + "; " + full.note);
  const auto mono = mrs::embedding::detail::find_monomorphism(sub, super, {});
  if (mono.answer == mrs::embedding::Answer::yes) {
    if (!oracle) fail("a monomorphism where the oracle finds no embedding");
    if (!mrs::proofs::check_embedding(sub, super, *mono.witness).ok) fail("checker rejects a monomorphism");
  }
  return 0;
}
