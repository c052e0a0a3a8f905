# SPDX-License-Identifier: BSD-3-Clause
# mrs::decision: the sensing pipeline of thesis chapter 3 (storage reduction, score tables, event and periodic
# decisions) and its storage baselines. It knows nothing of graphs (docs/style.md layering).
mrs_add_layer(NAME decision PUBLIC_DEPS mrs::core PRIVATE_DEPS fmt::fmt nlohmann_json::nlohmann_json)
