// Output paths checked before a command computes anything (io/output_path.hpp): an empty one is
// a usage error naming the option; one that is an input of the command, by whatever name (a
// hard link, a symbolic link, a relative path), is refused; "-" and a new name pass.
#include <gtest/gtest.h>

#include "support/file_test_support.hpp"
#include "support/test_support.hpp"

#include <filesystem>
#include <string>

#include "core/error.hpp"
#include "io/io_errors.hpp"
#include "io/output_path.hpp"

namespace reentry::io {
namespace {

namespace fs = std::filesystem;

TEST(OutputPath, AnEmptyPathIsAUsageErrorNamingTheOption) {
  try {
    check_output_path("", "--out");
    FAIL() << "nothing thrown";
  } catch (const usage_error& e) {
    EXPECT_STREQ(e.what(), "--out: the file name is empty; give a path, or - for standard output");
  }
  // Still an input_error, so a handler of bad input (exit 2) catches it.
  EXPECT_THROW(check_output_path("", "-o"), input_error);
  EXPECT_THROW(check_output_path(std::string("a\0b", 3), "--out"), usage_error);
  EXPECT_NO_THROW(check_output_path("-", "--out"));
  EXPECT_NO_THROW(check_output_path("trajectory.csv", "--out"));
}

// A report or figure is drawn after the work: a folder that is not there, or a path that is a
// folder, is refused before it. A file in an existing folder (also a relative name, in ".") and
// "-" pass. (The read-only folder: cli.test_bad_input, as the user nobody where run as root.)
TEST(OutputPath, AnOutputDrawnLaterNeedsItsFolder) {
  temporary_folder dir;
  EXPECT_EQ(error_of([&] { check_output_folder(dir / "none/r.html", "--report"); }),
            "--report " + (dir / "none/r.html") + ": the folder " + (dir / "none") +
                " does not exist; make it first, or give another path");
  EXPECT_EQ(error_of([&] { check_output_folder(dir.path().string(), "--report"); }),
            "--report " + dir.path().string() + " is a folder; give a file name in it");
  write_text(dir / "file", "x");
  EXPECT_EQ(error_of([&] { check_output_folder(dir / "file/r.html", "--plot"); }),
            "--plot " + (dir / "file/r.html") + ": " + (dir / "file") +
                " is not a folder; give another path");
  // A name ending in / would be a folder: creating it would not help.
  EXPECT_EQ(error_of([&] { check_output_folder(dir / "none/", "--report"); }),
            "--report " + (dir / "none/") + " ends in /; give a file name");
  // Beyond a file on the way, the folder cannot be reached (ENOTDIR).
  EXPECT_EQ(error_of([&] { check_output_folder(dir / "file/sub/r.html", "--report"); }),
            "--report " + (dir / "file/sub/r.html") + ": the folder " + (dir / "file/sub") +
                " cannot be reached: Not a directory");
  EXPECT_THROW(check_output_folder(dir / "none/r.html", "--report"), input_error);
  EXPECT_NO_THROW(check_output_folder(dir / "r.html", "--report"));
  EXPECT_NO_THROW(check_output_folder("r.html", "--report"));
  EXPECT_NO_THROW(check_output_folder("-", "--report"));
  EXPECT_NO_THROW(check_output_folder("", "--report"));
}

TEST(OutputPath, TheInputItselfIsRefusedByAnyName) {
  temporary_folder dir;
  const std::string scenario = dir / "s.toml";
  write_text(scenario, "name = \"x\"\n");
  fs::create_directory(dir / "sub");
  input_files inputs;
  inputs.add(scenario, "the scenario file");
  ASSERT_FALSE(inputs.empty());

  EXPECT_EQ(error_of([&] { refuse_if_input(scenario, "--out", inputs); }),
            "--out " + scenario + " is the scenario file " + scenario +
                ": refusing to overwrite an input");
  // A hard link: another name, the same inode.
  fs::create_hard_link(scenario, dir / "hard.csv");
  EXPECT_EQ(error_of([&] { refuse_if_input(dir / "hard.csv", "-o", inputs); }),
            "-o " + (dir / "hard.csv") + " is the scenario file " + scenario +
                ": refusing to overwrite an input");
  // A symbolic link to it, a relative path, a path through another folder.
  fs::create_symlink(scenario, dir / "link.csv");
  EXPECT_CONTAINS(error_of([&] { refuse_if_input(dir / "link.csv", "--out", inputs); }),
                  "refusing to overwrite an input");
  const std::string relative = fs::relative(scenario, fs::current_path()).string();
  ASSERT_NE(relative, scenario);
  EXPECT_CONTAINS(error_of([&] { refuse_if_input(relative, "--out", inputs); }),
                  "--out " + relative + " is the scenario file");
  EXPECT_CONTAINS(error_of([&] { refuse_if_input(dir / "sub/../s.toml", "--out", inputs); }),
                  "refusing to overwrite an input");
}

TEST(OutputPath, AnInputNamedThroughALinkIsKnownByWhatItIs) {
  temporary_folder dir;
  write_text(dir / "aero.csv", "altitude_ft,cl,cd\n");
  write_text(dir / "s.toml", "");
  fs::create_symlink(dir / "aero.csv", dir / "aero-link.csv");
  input_files inputs;
  inputs.add(dir / "s.toml", "the scenario file");
  inputs.add(dir / "aero-link.csv", "the aero table file");
  EXPECT_EQ(error_of([&] { refuse_if_input(dir / "aero.csv", "--out", inputs); }),
            "--out " + (dir / "aero.csv") + " is the aero table file " + (dir / "aero-link.csv") +
                ": refusing to overwrite an input");
}

TEST(OutputPath, OtherFilesNewNamesAndStandardOutputPass) {
  temporary_folder dir;
  write_text(dir / "s.toml", "");
  write_text(dir / "old.csv", "");
  input_files inputs;
  inputs.add(dir / "s.toml", "the scenario file");
  inputs.add(dir / "missing.csv", "the aero table file");  // not there: not recorded
  EXPECT_EQ(inputs.files().size(), 1u);
  EXPECT_NO_THROW(refuse_if_input(dir / "old.csv", "--out", inputs));  // another file
  EXPECT_NO_THROW(refuse_if_input(dir / "new.csv", "--out", inputs));  // not there yet
  EXPECT_NO_THROW(refuse_if_input("-", "--out", inputs));
  EXPECT_NO_THROW(refuse_if_input(dir / "s.toml", "--out", input_files{}));
  // A name copied to a new file is no longer the input: inodes, not names, are compared.
  fs::copy_file(dir / "s.toml", dir / "copy.toml");
  EXPECT_NO_THROW(refuse_if_input(dir / "copy.toml", "--out", inputs));
}

}  // namespace
}  // namespace reentry::io
