# SPDX-License-Identifier: BSD-3-Clause
# mrs::embedding: does one design embed in another (thesis chapter 5, docs/design/embedding.md)? Every yes is checked by
# mrs::proofs. The `sat` stage links CaDiCaL (cmake/FindCaDiCaL.cmake).
find_package(CaDiCaL REQUIRED)
mrs_add_layer(NAME embedding PUBLIC_DEPS mrs::graph mrs::proofs PRIVATE_DEPS mrs::core CaDiCaL::CaDiCaL)
