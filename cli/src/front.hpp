// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The `mrs` front: a small executable holding the commands whose whole process must start fast (embed, generate,
// show), linked only to the layers they use. Every other command, `mrs --help`, `mrs --version` and a bare `mrs`
// are handed to `mrs-full` (every command, OMPL, Open MPI, ...) by execv, with the same arguments, so their output,
// exit codes and signals are those of the full tool. Without this, every `mrs embed` paid 10 ms of CPU for loading
// and relocating the 22 shared libraries that only `plan` and `sweep` use (embedding/README.md, "Start-up").

namespace mrs::cli {

/// In the front executable: returns when argv[1] names a command registered in this executable; otherwise
/// replaces the process by mrs-full (next to this executable, or in ../libexec/mrs/), or prints why it cannot and
/// exits with 2. In mrs-full it is never called.
void forward_unless_local(int argc, char** argv);

}  // namespace mrs::cli
