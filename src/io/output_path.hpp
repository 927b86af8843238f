#pragma once
// What a command checks about its output paths before it computes anything: that one was given,
// and that it is none of the command's own inputs ("the input is never the output"), so that
// `reentry run s.toml --out s.toml` is refused instead of replacing the scenario with a CSV.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace reentry::io {

// Throws usage_error (io/io_errors.hpp) "OPTION: the file name is empty; give a path, or - for
// standard output" when `path` is empty, and "OPTION: the file name contains a NUL character"
// when it holds one (a string from Python may).
void check_output_path(const std::string& path, std::string_view option_name);

// For an output written only at the end of the work (a report or a figure drawn after a Monte
// Carlo): throws input_error now rather than after the work when `path` ends in /, is a folder
// ("OPTION PATH is a folder; give a file name in it"), or its folder does not exist ("OPTION
// PATH: the folder DIR does not exist; make it first, or give another path"), cannot be reached,
// is not a folder or is not writable (access(2)). "-", an existing file that is not a regular one
// (a FIFO, a device: written directly), an empty path and one with a NUL pass (check_output_path
// reports those).
void check_output_folder(const std::string& path, std::string_view option_name);

// The files a command reads, known by device and inode (stat, following symbolic links) rather
// than by name, so that a hard link, a symbolic link or a relative path to one is recognised.
class input_files {
 public:
  // Records the file at `path` as `what`, with its article, e.g. "the scenario file". A path that
  // cannot be stat'ed (a missing file) is not recorded: reading it reports that.
  void add(const std::string& path, std::string_view what);
  bool empty() const { return m_files.empty(); }

  struct file {
    std::uintmax_t device = 0;
    std::uintmax_t inode = 0;
    std::string path;  // as given
    std::string what;
  };
  const std::vector<file>& files() const { return m_files; }

 private:
  std::vector<file> m_files;
};

// Throws input_error "OPTION OUTPUT is WHAT INPUT: refusing to overwrite an input", e.g.
//   --out s.csv is the scenario file s.toml: refusing to overwrite an input
// when `output_path` (following symbolic links) is the same file as one of `inputs` (the same
// st_dev and st_ino; names are never compared). "-" and a path that does not exist yet pass.
void refuse_if_input(const std::string& output_path, std::string_view option_name,
                     const input_files& inputs);

}  // namespace reentry::io
