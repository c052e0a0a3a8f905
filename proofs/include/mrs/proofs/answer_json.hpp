// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// The JSON form of a certificate of no, and the reader of a saved `mrs embed --json` answer (a yes witness or a
/// no certificate) for `mrs embed SUB SUPER --verify ANSWER.json`. Opt-in, as graph/json.hpp: including it brings
/// nlohmann/json in. Modules are named by their labels as the design files give them (a number stays a number).
///
/// Certificate JSON (`"certificate"` of a no):
/// - `{"kind": "counting", "class": "degree-at-least", "degree": 3, "sub": 12, "super": 10}` ("degree" only for
///   degree-at-least; classes from kCountedClasses);
/// - `{"kind": "hall", "sub": [labels], "super": [labels]}`;
/// - `{"kind": "tree-table", "root": label, "refuted": label, "entries": [...]}`, each entry R(u, w | x) refuted by
///   a Hall set: `[u, w, x or null, [children in the Hall set], [branches they reach]]`;
/// - `{"kind": "exit", "steps": [...]}`, each step `{"forced": [sub labels]}`, `{"exit": [u, v], "hall": [sub
///   labels]}`, `{"empty": u}` or `{"short": [sub labels]}`;
/// - `{"kind": "search", "steps": [...]}`, each step `["place", u]`, `["to", v]`, `["finish", link index]`,
///   `["route", link index]`, `["via", w]`, `["done"]`, `["fail-empty", u]`, `["fail-exits", u]` or
///   `["fail-count"]` (a link index counts the sub-design's links in file order, from 0);
/// - `{"kind": "face-order", "walk": [super labels], "cases": n};
/// - `{"kind": "clausal", "proof": "base64"}`: the binary DRAT proof (no_certificate.hpp, ClausalCertificate) as
///   padded base64 (RFC 4648), about 4/3 of the proof's bytes.

#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "mrs/core/json_reader.hpp"
#include "mrs/graph/design.hpp"
#include "mrs/proofs/embedding_witness.hpp"
#include "mrs/proofs/no_certificate.hpp"

namespace mrs::proofs {

/// `certificate` as JSON, labels from the designs it refers to. O(size of the certificate).
[[nodiscard]] nlohmann::ordered_json to_json(const graph::Design& sub, const graph::Design& super,
                                             const NoCertificate& certificate);

/// Reads a certificate at `cursor`; labels must name modules of the designs. Bad input throws InputError with the
/// file and the JSON path (e.g. `certificate.entries[4].hall[1]`).
[[nodiscard]] NoCertificate certificate_from_json(const JsonCursor& cursor, const graph::Design& sub,
                                                  const graph::Design& super);

/// What a saved answer claims: `embeds` true with `witness`, false with `certificate` (nullopt when the answer
/// says it has none), or null (undecided: nothing to verify).
struct SavedAnswer {
  std::optional<bool> embeds;
  std::optional<EmbeddingWitness> witness;
  std::optional<NoCertificate> certificate;
};

/// Reads an `mrs embed --json` answer (the keys that command writes; unknown keys are an error). O(file size).
[[nodiscard]] SavedAnswer saved_answer_from_json(const JsonCursor& cursor, const graph::Design& sub,
                                                 const graph::Design& super);

/// Verifies a saved answer with proofs/ alone: a yes by check_embedding, a no by check_no_embedding; an
/// undecided answer or a no without a certificate does not hold (reason says why).
[[nodiscard]] CheckResult check_saved_answer(const graph::Design& sub, const graph::Design& super,
                                             const SavedAnswer& answer);

}  // namespace mrs::proofs
