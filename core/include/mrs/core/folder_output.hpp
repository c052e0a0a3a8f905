// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// A folder output (`mrs sweep --report -o DIR`, `mrs demo -o DIR`) built whole: every file is written into a hidden
/// temporary folder beside DIR, and only publish() puts them in place, so that a full disk, a refused file or an
/// interrupt never leaves figures without their report.md.

#include <filesystem>
#include <string>

namespace mrs {

class FolderOutput {
 public:
  /// Checks `target` and creates the temporary folder `.NAME.tmp-N` beside it (registered for removal on
  /// SIGINT/SIGTERM). Throws mrs::InputError naming `target` when it is empty, exists and is not a folder (a
  /// file, a device, a FIFO), cannot be looked at (a symbolic link loop) or its parent cannot be written.
  explicit FolderOutput(const std::string& target);
  /// Removes the temporary folder unless publish() ran.
  ~FolderOutput();
  FolderOutput(const FolderOutput&) = delete;
  FolderOutput& operator=(const FolderOutput&) = delete;

  /// Where to write the files.
  [[nodiscard]] const std::filesystem::path& path() const { return temporary_; }

  /// Puts the files in place: a missing `target` becomes the temporary folder by one rename; into an existing
  /// folder each entry is renamed over its namesake (`last`, e.g. report.md, after all others), other files
  /// there are kept. Throws mrs::InputError when a rename fails.
  void publish(const std::string& last = "report.md");

 private:
  std::string target_;
  std::filesystem::path temporary_;
  bool published_ = false;
};

/// `text` with the temporary folder of every folder output this process made replaced by the folder it stands for,
/// so that an error met while writing into one (a full disk) names the folder the user asked for.
std::string as_published(std::string text);

}  // namespace mrs
