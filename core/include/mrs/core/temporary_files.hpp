// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// Temporary files and folders that must not outlive an interrupted process. An atomic write's hidden temporary file
/// and a folder output's temporary folder are registered while they exist; on SIGINT, SIGTERM or SIGHUP the handlers
/// (installed at the first registration) remove every registered path with async-signal-safe system calls only, then
/// end the process as the signal would have (same signal, default action).

#include <string>

namespace mrs {

/// Registers `path` (a file, or a folder removed with its contents) for removal on SIGINT, SIGTERM and SIGHUP.
/// At most 64 paths are registered at once; more are not tracked (they are still removed on the normal path).
void register_temporary(const std::string& path);

/// Forgets `path` (after it was renamed into place or removed).
void unregister_temporary(const std::string& path);

}  // namespace mrs
