#pragma once
/// \file
/// Writing output files atomically: nothing half-written is ever left under the final name.

#include <string>
#include <string_view>

namespace mrs {

/// Writes `contents` to a temporary file beside `path`, flushes it, then renames it over `path`.
/// On any failure the temporary file is removed and mrs::InputError is thrown naming `path`;
/// `path` itself is either untouched or complete. `-` writes to standard output instead.
void write_file_atomically(const std::string& path, std::string_view contents);

/// Reads a whole file (`-` reads standard input). Throws mrs::InputError naming `path` if it cannot be read.
[[nodiscard]] std::string read_file(const std::string& path);

}  // namespace mrs
