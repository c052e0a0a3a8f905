# mrs::core: what every layer shares and nothing else: the input-error type, MRS_ASSERT, atomic file writes.
mrs_add_layer(NAME core PUBLIC_DEPS nlohmann_json::nlohmann_json PRIVATE_DEPS fmt::fmt)
