// Writing output files (io/output_writer.hpp, and write_file_atomically and streamed_file made of
// it): a FIFO or a device is written in place and stays what it was; a regular file is replaced
// whole through a temporary of its own, keeping its mode; nothing planted at a temporary name is
// followed; concurrent writers never mix; no temporary survives a failure. Every FIFO, link and
// device node is made in the test's own folder.
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>

#include "support/file_test_support.hpp"
#include "support/test_support.hpp"

#include <algorithm>
#include <atomic>
#include <cctype>
#include <csignal>
#include <filesystem>
#include <set>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "core/error.hpp"
#include "io/io_errors.hpp"
#include "io/output_file.hpp"
#include "io/output_writer.hpp"
#include "io/streamed_file.hpp"

namespace reentry::io {
namespace {

namespace fs = std::filesystem;

// The names in `dir` (hidden ones included: a temporary is hidden).
std::set<std::string> names_in(const fs::path& dir) {
  std::set<std::string> out;
  for (const auto& entry : fs::directory_iterator(dir))
    out.insert(entry.path().filename().string());
  return out;
}

std::string lines(const std::string& tag, int count) {
  std::string out;
  for (int i = 0; i < count; ++i)
    out += tag + "," + std::to_string(i) + ",0.125,-3.5e+02\n";
  return out;
}

mode_t mode_of(const std::string& path) {
  struct stat st {};
  ::stat(path.c_str(), &st);
  return st.st_mode & 07777;
}

ino_t inode_of(const std::string& path) {
  struct stat st {};
  ::stat(path.c_str(), &st);
  return st.st_ino;
}

// `path` is "<dir>/.<name>.XXXXXX", X a letter or a digit (the pattern output_writer.hpp states).
bool is_temporary_of(const std::string& path, const fs::path& dir, const std::string& name) {
  const fs::path p(path);
  const std::string leaf = p.filename().string();
  const std::string stem = "." + name + ".";
  if (p.parent_path() != dir || leaf.size() != stem.size() + 6 || leaf.rfind(stem, 0) != 0)
    return false;
  return std::all_of(leaf.begin() + static_cast<std::ptrdiff_t>(stem.size()), leaf.end(),
                     [](char c) { return std::isalnum(static_cast<unsigned char>(c)) != 0; });
}

// The message of the output_error `f` throws, or "(nothing thrown)".
template <typename F>
std::string output_error_of(F f) {
  try {
    f();
  } catch (const output_error& e) {
    return e.what();
  }
  return "(nothing thrown)";
}

// Reads the FIFO at `path` on another thread. The test holds a writing end of its own (O_RDWR,
// which never waits) until received(), so that the reading end is open before any writer comes
// (the reader's open does not wait either) and the reader sees the end only once the test says
// so. Neither side can wait forever, even when a writer wrongly replaced the FIFO by a regular
// file: the reader then receives nothing, and the test fails.
class fifo_reader {
 public:
  explicit fifo_reader(const std::string& path)
      : m_keep(::open(path.c_str(), O_RDWR)),
        m_fd(::open(path.c_str(), O_RDONLY)),
        m_thread([this] {
          char buffer[4096];
          ssize_t n = 0;
          while (m_fd >= 0 && (n = ::read(m_fd, buffer, sizeof buffer)) > 0)
            m_received.append(buffer, static_cast<std::size_t>(n));
        }) {}
  ~fifo_reader() { static_cast<void>(received()); }
  fifo_reader(const fifo_reader&) = delete;
  fifo_reader& operator=(const fifo_reader&) = delete;

  // Everything written, once the writer has closed.
  const std::string& received() {
    if (m_keep >= 0) {
      ::close(m_keep);
      m_keep = -1;
    }
    if (m_thread.joinable())
      m_thread.join();
    if (m_fd >= 0) {
      ::close(m_fd);
      m_fd = -1;
    }
    return m_received;
  }

 private:
  int m_keep;
  int m_fd;
  std::string m_received;
  std::thread m_thread;
};

// ---------------------------------------------------------------------------------------------
// Targets that are not regular files: written in place, never replaced.

TEST(OutputWriter, AFifoReceivesTheContentAndStaysAFifo) {
  temporary_folder dir;
  const std::string fifo = dir / "trajectory.csv";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const std::string content = lines("row", 10000);  // 400 KB: more than the pipe holds
  fifo_reader reader(fifo);
  write_file_atomically(fifo, content);
  EXPECT_EQ(reader.received(), content);
  EXPECT_EQ(file_type(fifo), S_IFIFO);
  EXPECT_EQ(names_in(dir.path()), std::set<std::string>{"trajectory.csv"});

  // Streamed, and through a symbolic link to the FIFO (the link stays a link).
  fs::create_symlink(fifo, dir / "link.csv");
  fifo_reader second(fifo);
  {
    streamed_file out(dir / "link.csv");
    out.write("sample,value\n");
    out.write(lines("s", 3000));
    out.finish();
  }
  EXPECT_EQ(second.received(), "sample,value\n" + lines("s", 3000));
  EXPECT_EQ(file_type(fifo), S_IFIFO);
  EXPECT_EQ(file_type(dir / "link.csv", false), S_IFLNK);
}

TEST(OutputWriter, AFifoWhoseReaderLeftReportsTheBrokenPipe) {
  temporary_folder dir;
  const sigpipe_ignored quiet;
  const std::string fifo = dir / "fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  // A reader is there when the writer opens (so the open does not wait), and gone before a
  // single byte is read.
  const int reader = ::open(fifo.c_str(), O_RDONLY | O_NONBLOCK);
  ASSERT_GE(reader, 0);
  output_writer out(fifo);
  ::close(reader);
  const std::string message = output_error_of([&] {
    out.write(std::string(1 << 20, 'x'));
    out.commit();
  });
  EXPECT_EQ(message, fifo + ": cannot write: Broken pipe");
  EXPECT_EQ(file_type(fifo), S_IFIFO);
}

TEST(OutputWriter, ACharacterDeviceStaysADevice) {
  temporary_folder dir;
  const std::string null = dir / "null";
  if (!make_character_device(null, 1, 3))  // /dev/null's numbers
    GTEST_SKIP() << "no usable device node here (not root, no CAP_MKNOD, or mounted nodev)";
  write_file_atomically(null, lines("row", 100));
  streamed_file out(null);
  out.write(lines("row", 100));
  out.finish();
  struct stat st {};
  ASSERT_EQ(::lstat(null.c_str(), &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode));
  EXPECT_EQ(major(st.st_rdev), 1u);
  EXPECT_EQ(minor(st.st_rdev), 3u);
  EXPECT_EQ(names_in(dir.path()), std::set<std::string>{"null"});
}

TEST(OutputWriter, AFullDeviceReportsTheError) {
  temporary_folder dir;
  const std::string full = dir / "full";
  if (!make_character_device(full, 1, 7))  // /dev/full's numbers, on a node of the test's own
    GTEST_SKIP() << "no usable device node here (not root, no CAP_MKNOD, or mounted nodev)";
  EXPECT_EQ(output_error_of([&] { write_file_atomically(full, "rows\n"); }),
            full + ": cannot write: No space left on device");
  // Streamed: the small write is buffered, the error comes at finish().
  streamed_file out(full);
  out.write("rows\n");
  EXPECT_EQ(output_error_of([&] { out.finish(); }),
            full + ": cannot write: No space left on device");
  EXPECT_EQ(file_type(full), S_IFCHR);
  EXPECT_EQ(names_in(dir.path()), std::set<std::string>{"full"});
}

TEST(OutputWriter, ADirectoryASocketAndABlockDeviceAreRefused) {
  temporary_folder dir;
  fs::create_directory(dir / "out");
  EXPECT_CONTAINS(error_of([&] { write_file_atomically(dir / "out", "x"); }),
                  dir / "out" + ": is a directory, not a file to write the output to");
  EXPECT_CONTAINS(error_of([&] { write_file_atomically(dir / "out" + "/", "x"); }),
                  "is a directory");
  // A new name ending in a slash names a folder.
  EXPECT_CONTAINS(error_of([&] { write_file_atomically(dir / "new" + "/", "x"); }),
                  "names a directory");
  if (::mknod((dir / "disk").c_str(), S_IFBLK | 0600, makedev(7, 0)) == 0) {
    EXPECT_CONTAINS(error_of([&] { write_file_atomically(dir / "disk", "x"); }),
                    ": is a block device, not a file to write the output to");
    EXPECT_EQ(file_type(dir / "disk"), S_IFBLK);
  }
}

// ---------------------------------------------------------------------------------------------
// Regular files: a temporary of their own, renamed over them.

TEST(OutputWriter, ARegularFileIsReplacedWholeAndKeepsItsMode) {
  temporary_folder dir;
  const std::string target = dir / "LOAD.DAT";
  write_text(target, "old contents\n");
  ASSERT_EQ(::chmod(target.c_str(), 0640), 0);
  const ino_t old_inode = inode_of(target);
  const int old_reader = ::open(target.c_str(), O_RDONLY);  // a reader that has it open

  output_writer out(target);
  // The temporary: beside the target, hidden, ".LOAD.DAT." and 6 letters or digits.
  EXPECT_TRUE(is_temporary_of(out.temporary_path(), dir.path(), "LOAD.DAT"))
      << out.temporary_path();
  out.write(lines("new", 5000));
  EXPECT_EQ(file_text(target), "old contents\n");  // until commit, readers see the old file
  out.commit();

  EXPECT_EQ(file_text(target), lines("new", 5000));
  EXPECT_EQ(mode_of(target), 0640u);
  EXPECT_NE(inode_of(target), old_inode);  // replaced, not rewritten in place
  char buffer[64] = {};
  EXPECT_EQ(::read(old_reader, buffer, sizeof buffer - 1), 13);
  EXPECT_STREQ(buffer, "old contents\n");  // the reader's file was never cut short
  ::close(old_reader);
  EXPECT_TRUE(out.temporary_path().empty());
  EXPECT_EQ(names_in(dir.path()), std::set<std::string>{"LOAD.DAT"});
}

TEST(OutputWriter, ANewFileGetsTheModeOfAnyNewFile) {
  temporary_folder dir;
  const mode_t old_mask = ::umask(027);
  write_file_atomically(dir / "a.csv", "x\n");
  ::umask(0);
  write_file_atomically(dir / "b.csv", "x\n");
  ::umask(old_mask);
  EXPECT_EQ(mode_of(dir / "a.csv"), 0640u);  // 0666 & ~027
  EXPECT_EQ(mode_of(dir / "b.csv"), 0666u);
  // An existing file keeps its own mode whatever the umask; set-id bits go, as on a write.
  write_text(dir / "c.csv", "old\n");
  ASSERT_EQ(::chmod((dir / "c.csv").c_str(), 06751), 0);
  write_file_atomically(dir / "c.csv", "new\n");
  EXPECT_EQ(mode_of(dir / "c.csv"), 0751u);
}

TEST(OutputWriter, RootRewritingAUsersFileLeavesItTheUsers) {
  if (::geteuid() != 0)
    GTEST_SKIP() << "only root can give a file away";
  temporary_folder dir;
  const std::string target = dir / "theirs.csv";
  write_text(target, "old\n");
  ASSERT_EQ(::chown(target.c_str(), 65534, 65534), 0);
  write_file_atomically(target, "new\n");
  struct stat st {};
  ASSERT_EQ(::stat(target.c_str(), &st), 0);
  EXPECT_EQ(st.st_uid, 65534u);
  EXPECT_EQ(st.st_gid, 65534u);
  EXPECT_EQ(file_text(target), "new\n");
}

TEST(OutputWriter, ASymbolicLinkGivenAsTheTargetIsWrittenThrough) {
  temporary_folder dir;
  fs::create_directory(dir / "data");
  write_text(dir / "data/real.csv", "old\n");
  fs::create_symlink("data/real.csv", dir / "link.csv");  // relative, as users make them
  {
    output_writer out(dir / "link.csv");
    // The temporary is beside the file the rename replaces, in data/.
    EXPECT_EQ(fs::path(out.temporary_path()).parent_path(), dir.path() / "data");
    out.write("new\n");
    out.commit();
  }
  EXPECT_EQ(file_type(dir / "link.csv", false), S_IFLNK);
  EXPECT_EQ(fs::read_symlink(dir / "link.csv"), "data/real.csv");
  EXPECT_EQ(file_text(dir / "data/real.csv"), "new\n");
  // A dangling link names the file to create.
  fs::create_symlink(dir / "data/created.csv", dir / "dangling.csv");
  write_file_atomically(dir / "dangling.csv", "made\n");
  EXPECT_EQ(file_text(dir / "data/created.csv"), "made\n");
  EXPECT_EQ(file_type(dir / "dangling.csv", false), S_IFLNK);
  // A loop of links is an error, not a hang.
  fs::create_symlink(dir / "loop2", dir / "loop1");
  fs::create_symlink(dir / "loop1", dir / "loop2");
  EXPECT_CONTAINS(error_of([&] { write_file_atomically(dir / "loop1", "x"); }),
                  "Too many levels of symbolic links");
}

TEST(OutputWriter, LinksPlantedAtTheOldTemporaryNamesAreNotFollowed) {
  // Before, streamed_file wrote "FILE.partial" and write_file_atomically "FILE.tmp.<pid>",
  // following a symbolic link planted there.
  temporary_folder dir;
  write_text(dir / "victim", "precious\n");
  fs::create_symlink(dir / "victim", dir / "mc.csv.partial");
  fs::create_symlink(dir / "victim", dir / ("mc.csv.tmp." + std::to_string(::getpid())));
  {
    streamed_file out(dir / "mc.csv");
    out.write(lines("s", 100));
    out.finish();
  }
  write_file_atomically(dir / "mc.csv", lines("w", 100));
  EXPECT_EQ(file_text(dir / "victim"), "precious\n");
  EXPECT_EQ(file_type(dir / "mc.csv.partial", false), S_IFLNK);
  EXPECT_EQ(file_text(dir / "mc.csv"), lines("w", 100));
}

TEST(OutputWriter, NothingAtACandidateTemporaryNameIsOpened) {
  temporary_folder dir;
  write_text(dir / "victim", "precious\n");
  fs::create_symlink(dir / "victim", dir / ".out.csv.AAAAAA");         // a link to a file
  fs::create_symlink(dir / "would-be-made", dir / ".out.csv.BBBBBB");  // a dangling link
  write_text(dir / ".out.csv.CCCCCC", "someone else's temporary\n");   // a file
  std::vector<std::string> suffixes = {"AAAAAA", "BBBBBB", "CCCCCC", "DDDDDD"};
  std::size_t next = 0;
  const detail::temporary_file t = detail::create_temporary(
      dir.path().string(), "out.csv", [&] { return suffixes.at(next++); }, "out.csv");
  EXPECT_EQ(t.path, dir / ".out.csv.DDDDDD");
  ASSERT_GE(t.fd, 0);
  ::close(t.fd);
  EXPECT_EQ(file_text(dir / "victim"), "precious\n");
  EXPECT_FALSE(fs::exists(dir / "would-be-made"));
  EXPECT_EQ(file_type(dir / ".out.csv.AAAAAA", false), S_IFLNK);
  EXPECT_EQ(file_type(dir / ".out.csv.BBBBBB", false), S_IFLNK);
  EXPECT_EQ(file_text(dir / ".out.csv.CCCCCC"), "someone else's temporary\n");
  // When every name is taken, an error, not a loop.
  EXPECT_CONTAINS(error_of([&] {
                    (void)detail::create_temporary(
                        dir.path().string(), "out.csv", [] { return std::string("AAAAAA"); },
                        "out.csv");
                  }),
                  "out.csv: cannot create the output file: 100 temporary names");
}

TEST(OutputWriter, TwoWritersOfOneTargetEachHaveTheirOwnTemporary) {
  // Before, two runs given the same --out shared one FILE.partial: rows of both, interleaved.
  temporary_folder dir;
  const std::string target = dir / "mc.csv";
  const std::string first = lines("first", 3000);
  const std::string second = lines("second", 2000);
  {
    streamed_file a(target);
    streamed_file b(target);
    for (int i = 0; i < 3000; ++i) {
      a.write("first," + std::to_string(i) + ",0.125,-3.5e+02\n");
      if (i < 2000)
        b.write("second," + std::to_string(i) + ",0.125,-3.5e+02\n");
    }
    a.finish();
    EXPECT_EQ(file_text(target), first);
    b.finish();
  }
  EXPECT_EQ(file_text(target), second);  // the last to finish, whole
  EXPECT_EQ(names_in(dir.path()), std::set<std::string>{"mc.csv"});
}

TEST(OutputWriter, ConcurrentWritersNeverShowAMixedOrShortFile) {
  temporary_folder dir;
  const std::string target = dir / "out.csv";
  std::vector<std::string> contents;
  for (int w = 0; w < 4; ++w)
    contents.push_back(lines("writer" + std::to_string(w), 2000 + 500 * w));
  write_file_atomically(target, contents[0]);
  std::atomic<bool> done{false};
  std::atomic<int> bad_reads{0};
  std::atomic<int> reads{0};
  std::thread watcher([&] {
    while (!done) {
      const std::string seen = file_text(target);
      ++reads;
      if (std::find(contents.begin(), contents.end(), seen) == contents.end())
        ++bad_reads;
    }
  });
  std::vector<std::thread> writers;
  for (int w = 0; w < 4; ++w) {
    writers.emplace_back([&, w] {
      for (int i = 0; i < 25; ++i)
        write_file_atomically(target, contents[static_cast<std::size_t>(w)]);
    });
  }
  for (std::thread& t : writers)
    t.join();
  done = true;
  watcher.join();
  EXPECT_EQ(bad_reads, 0) << "of " << reads << " reads";
  EXPECT_NE(std::find(contents.begin(), contents.end(), file_text(target)), contents.end());
  EXPECT_EQ(names_in(dir.path()), std::set<std::string>{"out.csv"});
}

// ---------------------------------------------------------------------------------------------
// Failures: an error naming the path, and no temporary left.

TEST(OutputWriter, NoTemporaryIsLeftWhenAStreamIsAbandoned) {
  temporary_folder dir;
  const std::string target = dir / "mc.csv";
  write_text(target, "the previous run\n");
  try {
    streamed_file out(target);
    out.write(lines("s", 5000));  // past the buffer: the temporary has rows in it
    throw std::runtime_error("interrupted mid-stream");
  } catch (const std::runtime_error&) {
  }
  EXPECT_EQ(names_in(dir.path()), std::set<std::string>{"mc.csv"});
  {
    output_writer out(target);
    out.write(lines("s", 5000));
    EXPECT_TRUE(fs::exists(out.temporary_path()));
  }  // destroyed without commit
  EXPECT_EQ(names_in(dir.path()), std::set<std::string>{"mc.csv"});
  EXPECT_EQ(file_text(target), "the previous run\n");  // untouched
}

// RLIMIT_FSIZE lowered while it lives (SIGXFSZ ignored): a write past the size fails with EFBIG,
// the way a full disk fails one, also for root (who passes permission checks).
class file_size_limited {
 public:
  explicit file_size_limited(rlim_t bytes) : m_old_handler(std::signal(SIGXFSZ, SIG_IGN)) {
    ::getrlimit(RLIMIT_FSIZE, &m_old);
    rlimit lower = m_old;
    lower.rlim_cur = bytes;
    ::setrlimit(RLIMIT_FSIZE, &lower);
  }
  ~file_size_limited() {
    ::setrlimit(RLIMIT_FSIZE, &m_old);
    std::signal(SIGXFSZ, m_old_handler);
  }
  file_size_limited(const file_size_limited&) = delete;
  file_size_limited& operator=(const file_size_limited&) = delete;

 private:
  rlimit m_old{};
  void (*m_old_handler)(int);
};

TEST(OutputWriter, AFailedWriteRemovesTheTemporaryAndIsRepeated) {
  temporary_folder dir;
  const std::string target = dir / "trajectory.csv";
  write_text(target, "the previous run\n");
  std::string message;
  std::string again;
  std::string at_finish;
  std::set<std::string> left;
  {
    const file_size_limited limit(100000);
    streamed_file out(target);
    message = output_error_of([&] {
      for (int i = 0; i < 100; ++i)
        out.write(lines("row", 100));  // 100 x 3 KB
    });
    again = output_error_of([&] { out.write("more\n"); });
    at_finish = output_error_of([&] { out.finish(); });
    left = names_in(dir.path());  // before the stream is destroyed: removed at the failure
  }
  // Checked outside the limit: a failure message written to a log file could itself fail.
  EXPECT_EQ(left, std::set<std::string>{"trajectory.csv"});
  EXPECT_EQ(message, target + ": cannot write: File too large");
  EXPECT_EQ(again, message);
  EXPECT_EQ(at_finish, message);
  EXPECT_EQ(file_text(target), "the previous run\n");
  {
    const file_size_limited limit(1000);
    message = output_error_of([&] { write_file_atomically(target, lines("row", 100)); });
  }
  EXPECT_EQ(message, target + ": cannot write: File too large");
  EXPECT_EQ(names_in(dir.path()), std::set<std::string>{"trajectory.csv"});
}

TEST(OutputWriter, AFailedRenameRemovesTheTemporary) {
  temporary_folder dir;
  const std::string target = dir / "out.csv";
  output_writer out(target);
  out.write("x\n");
  fs::create_directory(target);  // the name became a folder meanwhile
  write_text(target + "/inside", "");
  EXPECT_EQ(output_error_of([&] {
              out.commit();
            }).rfind(target + ": cannot move the finished file into place: ", 0),
            0u);
  EXPECT_EQ(names_in(dir.path()), std::set<std::string>{"out.csv"});
}

TEST(OutputWriter, AFolderThatCannotBeWrittenLeavesNothing) {
  temporary_folder dir;
  fs::create_directory(dir / "read-only");
  ASSERT_EQ(::chmod((dir / "read-only").c_str(), 0555), 0);
  const std::string target = dir / "read-only" + "/out.csv";
  // And a folder inside one that cannot be searched: not reached, rather than not writable.
  fs::create_directories(dir / "locked/inner");
  ASSERT_EQ(::chmod((dir / "locked").c_str(), 0600), 0);
  const std::string hidden = dir / "locked/inner" + "/out.csv";
  const auto check = [&] {
    const std::string message = error_of([&] { write_file_atomically(target, "x\n"); });
    const std::string unreached = error_of([&] { write_file_atomically(hidden, "x\n"); });
    return message.find(target + ": cannot create the output file: the folder " +
                        dir / "read-only" + " is not writable: Permission denied") !=
               std::string::npos &&
           unreached.find(hidden + ": cannot write the file: the folder " + dir / "locked/inner" +
                          " cannot be reached: Permission denied") != std::string::npos &&
           names_in(dir.path() / "read-only").empty();
  };
  if (::geteuid() != 0) {
    EXPECT_TRUE(check());
    return;
  }
  // Root writes into any folder: the check runs in a child that is user "nobody".
  ASSERT_EQ(::chmod(dir.path().c_str(), 0755), 0);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    if (::setgid(65534) != 0 || ::setuid(65534) != 0)
      ::_exit(2);
    ::_exit(check() ? 0 : 1);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status));
  if (WEXITSTATUS(status) == 2)
    GTEST_SKIP() << "cannot become user nobody";
  EXPECT_EQ(WEXITSTATUS(status), 0) << "no Permission denied, or something was left";
}

TEST(OutputWriter, BadPathsAreRefusedBeforeAnythingIsMade) {
  temporary_folder dir;
  // A missing folder in the words of a report's folder check (io::check_output_folder).
  EXPECT_CONTAINS(error_of([&] { write_file_atomically(dir / "none/out.csv", "x"); }),
                  dir / "none/out.csv" + ": cannot create the output file: the folder " +
                      dir / "none" + " does not exist; make it first, or give another path");
  EXPECT_CONTAINS(error_of([&] { write_file_atomically(dir / "a" + std::string("\0b", 2), "x"); }),
                  dir / "a" + "\\0b: the path contains a NUL character");
  EXPECT_THROW(write_file_atomically("", "x"), usage_error);
  write_text(dir / "file", "");
  EXPECT_CONTAINS(error_of([&] { write_file_atomically(dir / "file" + "/out.csv", "x"); }),
                  "Not a directory");
  EXPECT_EQ(names_in(dir.path()), std::set<std::string>{"file"});
}

// ---------------------------------------------------------------------------------------------
// The writer's own contract.

TEST(OutputWriter, ManySmallAndLargeWritesArriveInOrder) {
  temporary_folder dir;
  std::string expected;
  {
    streamed_file out(dir / "out.csv");
    for (int i = 0; i < 20000; ++i) {
      const std::string piece =
          i % 1000 == 999 ? std::string(100000, 'L') + "\n" : std::to_string(i) + "\n";
      out.write(piece);
      expected += piece;
    }
    out.finish();
    out.finish();  // a second finish does nothing
    EXPECT_THROW(out.write("late\n"), std::logic_error);
  }
  EXPECT_EQ(file_text(dir / "out.csv"), expected);
}

TEST(OutputWriter, DashIsStandardOutput) {
  int fds[2];
  ASSERT_EQ(::pipe(fds), 0);
  std::string received;
  std::thread read = read_on_thread(fds[0], received);
  {
    const stdout_redirected redirect(fds[1]);
    ::close(fds[1]);
    write_file_atomically("-", "whole\n");
    streamed_file out("-");
    out.write("streamed\n");
    out.finish();
  }
  read.join();
  EXPECT_EQ(received, "whole\nstreamed\n");
  EXPECT_FALSE(fs::exists("-"));
}

}  // namespace
}  // namespace reentry::io
