# SPDX-License-Identifier: BSD-3-Clause
# mrs::graph: cells, modules, designs and configurations, the mrs-design-1 format, generators and the catalogue.
# Boost.Graph is used inside src/ only; public headers offer plain ranges.
mrs_add_layer(NAME graph PUBLIC_DEPS mrs::core PRIVATE_DEPS Boost::graph Eigen3::Eigen fmt::fmt nlohmann_json::nlohmann_json)
