// Outputs are checked before work and replaced all together or not at all
// (issue 16, item 5): the -o folder checks, StagedFiles, stale temporaries
// and the signal handler that removes the temporaries of a write in progress.
#include <versor/error.h>
#include <versor/io.h>

#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

#include "cli.h"
#include "support.h"

namespace versor {
namespace {

namespace fs = std::filesystem;

using test::Outcome;
using test::versor_cmd;

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// The names in `dir`, sorted.
std::vector<std::string> names_in(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

// ---- StagedFiles ------------------------------------------------------------------

TEST(StagedFiles, NothingIsReplacedUntilCommitAndAllAreThen) {
  test::TempDir dir;
  test::write_file(dir / "a.txt", "old a");
  test::write_file(dir / "b.txt", "old b");
  {
    StagedFiles files;
    files.stage(dir / "a.txt", [](std::ostream& o) { o << "new a"; });
    files.stage(dir / "b.txt", [](std::ostream& o) { o << "new b"; });
    EXPECT_EQ(test::read_file(dir / "a.txt"), "old a");
    EXPECT_EQ(test::read_file(dir / "b.txt"), "old b");
    EXPECT_EQ(names_in(dir.path()).size(), 4u);  // the two temporaries beside them
    files.commit();
  }
  EXPECT_EQ(test::read_file(dir / "a.txt"), "new a");
  EXPECT_EQ(test::read_file(dir / "b.txt"), "new b");
  EXPECT_EQ(names_in(dir.path()), (std::vector<std::string>{"a.txt", "b.txt"}));
}

TEST(StagedFiles, AFailureOnTheSecondFileLeavesTheFirstAsItWas) {
  test::TempDir dir;
  test::write_file(dir / "a.txt", "old a");
  fs::create_directories(dir / "b.txt");  // cannot be replaced by a file
  {
    StagedFiles files;
    files.stage(dir / "a.txt", [](std::ostream& o) { o << "new a"; });
    try {
      files.stage(dir / "b.txt", [](std::ostream& o) { o << "new b"; });
      FAIL() << "a folder was staged over";
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ErrorCode::Io);
      EXPECT_EQ(std::string(e.what()),
                "cannot write " + (dir / "b.txt").string() + ": it is a folder");
    }
    // (the caller gives up: no commit)
  }
  EXPECT_EQ(test::read_file(dir / "a.txt"), "old a");
  EXPECT_EQ(names_in(dir.path()), (std::vector<std::string>{"a.txt", "b.txt"}));
}

TEST(StagedFiles, AWriterThatThrowsLeavesNoTemporaryAndTheRestCommits) {
  test::TempDir dir;
  StagedFiles files;
  files.stage(dir / "a.txt", [](std::ostream& o) { o << "a"; });
  EXPECT_THROW(files.stage(dir / "b.txt",
                           [](std::ostream& o) {
                             o << "half";
                             throw Error(ErrorCode::Geometry, "stop");
                           }),
               Error);
  files.commit();  // what was staged whole is still written
  EXPECT_EQ(names_in(dir.path()), (std::vector<std::string>{"a.txt"}));
}

// The remains of a killed run are removed by the next write to the same
// output; a temporary another writer holds (locked) is left alone, and so
// are names that only look alike.
TEST(StagedFiles, StaleTemporariesAreRemovedOnTheNextWrite) {
  test::TempDir dir;
  test::write_file(dir / ".part.stl.tmp-AbC123", "killed run");
  test::write_file(dir / ".part.stl.tmp-held01", "a writer still at work");
  test::write_file(dir / ".part.stl.tmp-toolong", "not ours");
  test::write_file(dir / ".other.stl.tmp-AbC123", "another output's");
  const int held = ::open((dir / ".part.stl.tmp-held01").c_str(), O_RDONLY);
  ASSERT_GE(held, 0);
  ASSERT_EQ(::flock(held, LOCK_EX), 0);
  write_file_atomically(dir / "part.stl", [](std::ostream& o) { o << "new"; });
  ::close(held);
  EXPECT_EQ(names_in(dir.path()),
            (std::vector<std::string>{".other.stl.tmp-AbC123", ".part.stl.tmp-held01",
                                      ".part.stl.tmp-toolong", "part.stl"}));
  EXPECT_EQ(test::read_file(dir / "part.stl"), "new");
}

// A signal during a write: the handler removes the temporary, then the
// process ends by that signal; the old file is untouched. (The writer
// raises the signal itself, so the signal comes mid-write every time.) The
// death tests fork (gtest's default "fast" style), so the child writes in
// the parent's folder.
void signal_during_write(int sig) {
  test::TempDir dir;
  const fs::path out = dir / "part.stl";
  write_file_atomically(out, [](std::ostream& o) { o << "old"; });
  EXPECT_EXIT(
      {
        remove_temporaries_on_signal();
        remove_temporaries_on_signal();  // (a second call does nothing)
        write_file_atomically(out, [&](std::ostream& o) {
          o << "half of it";
          o.flush();
          ::raise(sig);
        });
        std::_Exit(0);  // not reached
      },
      ::testing::KilledBySignal(sig), "");
  EXPECT_EQ(names_in(dir.path()), (std::vector<std::string>{"part.stl"}));
  EXPECT_EQ(test::read_file(out), "old");
}

TEST(StagedFiles, SigtermDuringAWriteRemovesTheTemporary) {
  signal_during_write(SIGTERM);
}

TEST(StagedFiles, SigintDuringAWriteRemovesTheTemporary) {
  signal_during_write(SIGINT);
}

// Without the handler the temporary stays (what the next write removes):
// the death test above can fail.
TEST(StagedFiles, WithoutTheHandlerASignalLeavesTheTemporary) {
  test::TempDir dir;
  const fs::path out = dir / "part.stl";
  EXPECT_EXIT(
      {
        write_file_atomically(out, [&](std::ostream& o) {
          o << "half";
          o.flush();
          ::raise(SIGTERM);
        });
        std::_Exit(0);
      },
      ::testing::KilledBySignal(SIGTERM), "");
  const auto names = names_in(dir.path());
  ASSERT_EQ(names.size(), 1u);
  EXPECT_EQ(names.front().rfind(".part.stl.tmp-", 0), 0u) << names.front();
  write_file_atomically(out, [](std::ostream& o) { o << "whole"; });
  EXPECT_EQ(names_in(dir.path()), (std::vector<std::string>{"part.stl"}));
}

// ---- -o checked before the script runs --------------------------------------------

// A script that would leave a mark if it ran.
class Script {
 public:
  Script(const test::TempDir& dir, const std::string& source) : path_(dir / "s.lua") {
    test::write_file(path_, source);
  }
  Outcome run(std::vector<std::string> args) const {
    args.insert(args.begin(), path_.string());
    return versor_cmd(args);
  }

 private:
  fs::path path_;
};

const char* kFailsIfRun = "error('the script ran')\n";

TEST(OutputCheck, AMissingFolderFailsTheSameWayForAFileAndAFolderTarget) {
  test::TempDir dir;
  const Script s(dir, kFailsIfRun);
  const std::string missing = (dir / "missing").string();
  for (const std::string& output :
       {missing + "/x.stl", missing + "/", missing + "/x.png", missing + "/x.svg"}) {
    const Outcome r = s.run({"-o", output});
    EXPECT_EQ(r.status, 1) << output;
    EXPECT_EQ(r.err, "versor: cannot write " + output + ": the folder " + missing +
                         "/ does not exist (create it first)\n");
  }
  EXPECT_FALSE(fs::exists(missing));  // no folder made
}

TEST(OutputCheck, EveryOutputIsCheckedAndAFileIsNotAFolder) {
  test::TempDir dir;
  const Script s(dir, kFailsIfRun);
  test::write_file(dir / "file", "x");
  const Outcome r =
      s.run({"-o", (dir / "a.stl").string(), "-o", (dir / "file" / "b.stl").string()});
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.err, "versor: cannot write " + (dir / "file" / "b.stl").string() + ": the folder " +
                       (dir / "file").string() + "/ is not a folder\n");
  EXPECT_FALSE(fs::exists(dir / "a.stl"));
  const Outcome f = s.run({"-o", (dir / "file").string() + "/"});  // a file as DIR/
  EXPECT_EQ(f.status, 1);
  EXPECT_EQ(f.err, "versor: cannot write " + (dir / "file").string() + "/: the folder " +
                       (dir / "file").string() + "/ is not a folder\n");
}

TEST(OutputCheck, AnUnknownExtensionFailsBeforeTheScriptRuns) {
  test::TempDir dir;
  const Script s(dir, kFailsIfRun);
  const Outcome r = s.run({"-o", (dir / "x.step").string()});
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(contains(r.err, "unsupported format '.step'")) << r.err;
  EXPECT_FALSE(contains(r.err, "the script ran")) << r.err;
}

TEST(OutputCheck, AnUnwritableFolderFailsBeforeTheScriptRuns) {
  if (::geteuid() == 0) GTEST_SKIP() << "root writes into any folder";
  test::TempDir dir;
  const Script s(dir, kFailsIfRun);
  fs::create_directories(dir / "ro");
  fs::permissions(dir / "ro", fs::perms::owner_read | fs::perms::owner_exec);
  const Outcome r = s.run({"-o", (dir / "ro" / "x.stl").string()});
  fs::permissions(dir / "ro", fs::perms::owner_all);
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(contains(r.err, "the folder " + (dir / "ro").string() + "/ is not writable"))
      << r.err;
}

TEST(OutputCheck, FramesCheckThePatternsFolderOnce) {
  test::TempDir dir;
  const Script s(dir, kFailsIfRun);
  const std::string pattern = (dir / "out" / "f_%03d.png").string();
  const Outcome r = s.run({"--frames", "3", "-o", pattern});
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.err, "versor: cannot write " + pattern + ": the folder " + (dir / "out").string() +
                       "/ does not exist (create it first)\n");
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST(OutputCheck, WatchRefusesAMissingFolderAtOnce) {
  test::TempDir dir;
  const Script s(dir, kFailsIfRun);
  const std::string output = (dir / "missing" / "x.stl").string();
  const Outcome r = versor_cmd({"watch", (dir / "s.lua").string(), "-o", output});
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.err, "versor watch: cannot write " + output + ": the folder " +
                       (dir / "missing").string() + "/ does not exist (create it first)\n");
}

TEST(OutputCheck, ParamsListingWritesNothingSoChecksNothing) {
  test::TempDir dir;
  const Script s(dir, "local n = param('n', 3)\nreturn cube(n)\n");
  const Outcome r = s.run({"--params", "-o", (dir / "missing" / "x.stl").string()});
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "n = 3")) << r.out;
}

// ---- several files of one run: all or nothing --------------------------------------

TEST(OutputSets, APartThatCannotBeWrittenLeavesTheOtherPartsBytes) {
  test::TempDir dir;
  const std::string out = (dir / "m.stl").string();
  const Script first(dir, "return {a = cube(1), b = cube(2)}\n");
  ASSERT_EQ(first.run({"-o", out}).status, 0);
  const std::string a_before = test::read_file(dir / "m-a.stl");
  ASSERT_FALSE(a_before.empty());
  fs::remove(dir / "m-b.stl");
  fs::create_directories(dir / "m-b.stl");  // part b cannot be replaced
  const Script second(dir, "return {a = cube(3), b = cube(4)}\n");
  const Outcome r = second.run({"-o", out});
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(contains(r.err, "cannot write " + (dir / "m-b.stl").string() + ": it is a folder"))
      << r.err;
  EXPECT_EQ(test::read_file(dir / "m-a.stl"), a_before);
  EXPECT_EQ(names_in(dir.path()), (std::vector<std::string>{"m-a.stl", "m-b.stl", "s.lua"}));
}

TEST(OutputSets, SeveralOutputsAreReplacedTogether) {
  test::TempDir dir;
  const Script first(dir, "return cube(1)\n");
  ASSERT_EQ(first.run({"-o", (dir / "a.stl").string(), "-o", (dir / "b.off").string()}).status, 0);
  const std::string a_before = test::read_file(dir / "a.stl");
  // The OBJ's material file is a folder: the OBJ, written before it, and the
  // STL keep their bytes.
  test::write_file(dir / "c.obj", "old obj");
  fs::create_directories(dir / "c.mtl");
  const Script second(dir, "return cube(2):color('red')\n");
  const Outcome r = second.run({"-o", (dir / "a.stl").string(), "-o", (dir / "c.obj").string()});
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(contains(r.err, "cannot write " + (dir / "c.mtl").string() + ": it is a folder"))
      << r.err;
  EXPECT_EQ(test::read_file(dir / "a.stl"), a_before);
  EXPECT_EQ(test::read_file(dir / "c.obj"), "old obj");
  EXPECT_EQ(names_in(dir.path()),
            (std::vector<std::string>{"a.stl", "b.off", "c.mtl", "c.obj", "s.lua"}));
}

}  // namespace
}  // namespace versor
