// Atomic writes via files, devices, FIFOs and symlinks; all-or-none batches; no output on an input.
// Source: core/io/atomic_file.h, core/io/output_batch.h.
#include "core/io/atomic_file.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <thread>

#include "core/io/input_error.h"
#include "core/io/output_batch.h"
#include "core/io/output_guard.h"

namespace dsloc {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

fs::path Fresh(const std::string& name) {
  const fs::path dir = fs::path(::testing::TempDir()) / ("atomic_file_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string Slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

std::size_t EntriesIn(const fs::path& dir) {
  return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir), {}));
}

TEST(AtomicFile, ReplacesARegularFileAndLeavesNoTemporary) {
  const fs::path dir = Fresh("regular");
  std::ofstream(dir / "a.txt") << "old";
  WriteFileAtomically((dir / "a.txt").string(), "new");
  EXPECT_EQ(Slurp(dir / "a.txt"), "new");
  EXPECT_EQ(EntriesIn(dir), 1u);
}

TEST(AtomicFile, WritesThroughACharacterDeviceWithoutReplacingIt) {
  WriteFileAtomically("/dev/null", "text");
  struct stat s {};
  ASSERT_EQ(::stat("/dev/null", &s), 0);
  EXPECT_TRUE(S_ISCHR(s.st_mode));
  EXPECT_THAT(ErrorOf([] { WriteFileAtomically("/dev/full", "text"); }),
              HasSubstr("No space left on device"));
  ASSERT_EQ(::stat("/dev/full", &s), 0);
  EXPECT_TRUE(S_ISCHR(s.st_mode)) << "/dev/full was replaced";
}

TEST(AtomicFile, WritesThroughAFifoWithAReaderAndRefusesOneWithout) {
  const fs::path dir = Fresh("fifo");
  const fs::path fifo = dir / "f";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_THAT(ErrorOf([&] { WriteFileAtomically(fifo.string(), "x"); }),
              HasSubstr("a FIFO without a reader"));
  std::string got;
  std::thread reader([&] { got = Slurp(fifo); });
  // The reader opens the FIFO; retry until it has (the non-blocking open fails before).
  std::string err = "start";
  for (int i = 0; i < 200 && err != "no error"; ++i) {
    err = ErrorOf([&] { WriteFileAtomically(fifo.string(), "through the fifo"); });
    if (err != "no error") std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  reader.join();
  EXPECT_EQ(err, "no error");
  EXPECT_EQ(got, "through the fifo");
  EXPECT_TRUE(fs::is_fifo(fifo));
}

TEST(AtomicFile, FollowsASymlinkAndKeepsIt) {
  const fs::path dir = Fresh("symlink");
  fs::create_directories(dir / "real");
  std::ofstream(dir / "real" / "t.txt") << "old";
  fs::create_symlink("real/t.txt", dir / "link.txt");
  WriteFileAtomically((dir / "link.txt").string(), "new");
  EXPECT_TRUE(fs::is_symlink(dir / "link.txt"));
  EXPECT_EQ(Slurp(dir / "real" / "t.txt"), "new");
  EXPECT_EQ(EntriesIn(dir / "real"), 1u);
}

TEST(AtomicFile, RefusesFoldersDanglingSymlinksAndMissingFolders) {
  const fs::path dir = Fresh("refuse");
  fs::create_directories(dir / "sub");
  fs::create_symlink("nothing", dir / "dangling");
  EXPECT_THAT(ErrorOf([&] { WriteFileAtomically((dir / "sub").string(), "x"); }),
              HasSubstr("it is a folder"));
  EXPECT_THAT(ErrorOf([&] { WriteFileAtomically((dir / "dangling").string(), "x"); }),
              HasSubstr("symlink to a missing file"));
  EXPECT_THAT(ErrorOf([&] { WriteFileAtomically((dir / "no" / "f").string(), "x"); }),
              HasSubstr("does not exist"));
  EXPECT_FALSE(fs::exists(dir / "nothing"));
}

TEST(OutputBatch, AFailedAddLeavesNothingAndKeepsOldFiles) {
  const fs::path dir = Fresh("batch");
  std::ofstream(dir / "a.txt") << "old a";
  {
    OutputBatch batch;
    batch.Add((dir / "a.txt").string(), "new a");
    batch.Add((dir / "b.txt").string(), "new b");
    EXPECT_THROW(batch.Add((dir / "missing" / "c.txt").string(), "c"), InputError);
  }
  EXPECT_EQ(Slurp(dir / "a.txt"), "old a");
  EXPECT_FALSE(fs::exists(dir / "b.txt"));
  EXPECT_EQ(EntriesIn(dir), 1u);
}

TEST(OutputBatch, CommitPutsEveryFileInPlace) {
  const fs::path dir = Fresh("commit");
  OutputBatch batch;
  batch.Add((dir / "a.txt").string(), "a");
  batch.Add((dir / "b.txt").string(), "b");
  EXPECT_FALSE(fs::exists(dir / "a.txt"));
  batch.Commit();
  EXPECT_EQ(Slurp(dir / "a.txt"), "a");
  EXPECT_EQ(Slurp(dir / "b.txt"), "b");
  EXPECT_EQ(EntriesIn(dir), 2u);
  EXPECT_THROW(
      {
        OutputBatch twice;
        twice.Add((dir / "c.txt").string(), "1");
        twice.Add((dir / "c.txt").string(), "2");
      },
      InputError);
}

TEST(OutputGuard, CatchesTheSameFileUnderAnotherName) {
  const fs::path dir = Fresh("guard");
  std::ofstream(dir / "in.yaml") << "x: 1";
  fs::create_hard_link(dir / "in.yaml", dir / "hard.yaml");
  fs::create_symlink("in.yaml", dir / "soft.yaml");
  const std::vector<std::string> inputs{(dir / "in.yaml").string()};
  for (const char* out : {"in.yaml", "hard.yaml", "soft.yaml"}) {
    EXPECT_THAT(ErrorOf([&] { RefuseOutputsOverInputs({(dir / out).string()}, inputs); }),
                HasSubstr("it is the input file"))
        << out;
  }
  EXPECT_EQ(ErrorOf([&] { RefuseOutputsOverInputs({(dir / "new.txt").string()}, inputs); }),
            "no error");
  EXPECT_THAT(ErrorOf([&] {
                RefuseOutputsOverInputs({(dir / "o.txt").string(), (dir / "o.txt").string()}, {});
              }),
              HasSubstr("also the output"));
  EXPECT_EQ(ErrorOf([] { RefuseOutputsOverInputs({"/dev/null", "/dev/null"}, {}); }), "no error");
}

}  // namespace
}  // namespace dsloc
