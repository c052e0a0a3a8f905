// SPDX-License-Identifier: BSD-3-Clause
// embedding/src/face_order.hpp  (private to embedding/)
// A necessary condition of embedding on a planar super-design: the function modules that must land on one face
// of the super must be drawable on one face of the sub in that face's order (see face_order.cpp for the proof).
// It only ever proves no.
#pragma once

#include <optional>
#include <string>

#include "mrs/graph/design.hpp"
#include "mrs/proofs/no_certificate.hpp"

namespace mrs::embedding::detail {

/// A face-order no: why, and its certificate (the refuting face's walk and its number of cases,
/// proofs::FaceOrderCertificate).
struct FaceOrderRefutation {
  std::string why;  ///< empty: the condition holds or does not apply
  std::optional<proofs::NoCertificate> certificate;
};

/// `why` empty when the condition holds or does not apply (super not planar or not connected, nothing labelled,
/// or too many cases to try); otherwise why no embedding exists, with the certificate. About O(faces · cases ·
/// (|M1| + |L1|)), with at most kFaceOrderMaxCases cases in all.
[[nodiscard]] FaceOrderRefutation failed_face_order(const graph::Design& sub, const graph::Design& super);

/// Cases (assignments of the sub's function modules to arcs of a face) tried in all before the test gives up.
inline constexpr std::size_t kFaceOrderMaxCases = 4096;

}  // namespace mrs::embedding::detail
