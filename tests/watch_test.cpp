// The command on a terminal: `versor watch` (the test runs it on a thread,
// edits the script and the mesh it imports, reads one line a run, and ends
// it with SIGINT as Ctrl-C would) and the progress line of long runs.
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <mutex>
#include <streambuf>
#include <string>
#include <thread>
#include <vector>

#include "cli.h"
#include "support.h"

namespace versor {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

// A stream another thread may read while the watcher writes it.
class SharedText : public std::streambuf {
 public:
  std::vector<std::string> lines() {
    const std::lock_guard lock(mutex_);
    std::vector<std::string> out;
    std::size_t at = 0;
    for (std::size_t nl; (nl = text_.find('\n', at)) != std::string::npos; at = nl + 1)
      out.push_back(text_.substr(at, nl - at));
    return out;
  }
  // Waits (at most 20 s, generous for a loaded machine) for `n` lines.
  std::vector<std::string> wait_for(std::size_t n) {
    for (int i = 0; i < 2000 && lines().size() < n; ++i) std::this_thread::sleep_for(10ms);
    return lines();
  }

 protected:
  int overflow(int c) override {
    if (c == traits_type::eof()) return 0;
    const std::lock_guard lock(mutex_);
    text_ += static_cast<char>(c);
    return c;
  }
  std::streamsize xsputn(const char* s, std::streamsize n) override {
    const std::lock_guard lock(mutex_);
    text_.append(s, static_cast<std::size_t>(n));
    return n;
  }

 private:
  std::mutex mutex_;
  std::string text_;
};

// Saved as an editor saves: a new file renamed over the old one.
void save(const fs::path& p, const std::string& text) {
  test::write_file(fs::path(p.string() + ".swp"), text);
  fs::rename(p.string() + ".swp", p);
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(Watch, RunsAgainOnEachSaveAndKeepsGoingAfterErrors) {
  test::TempDir dir;
  const fs::path script = dir / "part.lua", out = dir / "part.stl";
  test::write_file(script, "return cube(1)\n");
  SharedText text, errors;
  std::ostream shared(&text), shared_err(&errors);
  int status = -1;
  std::thread watcher([&] {
    const std::vector<std::string> args{"versor", "watch", script.string(), "-o", out.string()};
    std::vector<const char*> argv;
    for (const auto& a : args) argv.push_back(a.c_str());
    status = lua::main(static_cast<int>(argv.size()), argv.data(), shared, shared_err);
  });
  std::vector<std::string> lines = text.wait_for(1);
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_TRUE(contains(lines[0], "wrote " + out.string() + ": 12 triangles, volume 1,"))
      << lines[0];
  EXPECT_EQ(lines[0][0], '[');

  save(script, "return cube(2)\n");
  lines = text.wait_for(2);
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_TRUE(contains(lines[1], "12 triangles, volume 8,")) << lines[1];

  // A mistake is one line naming the file and line, and the watch goes on;
  // the STL of the last good run stays.
  const std::string good = test::read_file(out);
  save(script, "local a = cube(3)\nerror('no lid yet')\nreturn a\n");
  lines = text.wait_for(3);
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_TRUE(contains(lines[2], "error: "));
  EXPECT_TRUE(contains(lines[2], "part.lua:2: no lid yet")) << lines[2];
  EXPECT_EQ(test::read_file(out), good);

  // A file the script imports is watched too.
  test::write_file(dir / "lid.stl", "");
  save(script, "return import('lid.stl')\n");
  lines = text.wait_for(4);
  ASSERT_EQ(lines.size(), 4u);
  EXPECT_TRUE(contains(lines[3], "error: ")) << lines[3];  // an empty STL is no mesh
  {
    // A good mesh arrives in lid.stl: the cube of 1 written by versor itself.
    test::write_file(dir / "one.lua", "return cube(1)\n");
    ASSERT_EQ(
        test::versor_cmd({(dir / "one.lua").string(), "-o", (dir / "one.stl").string()}).status, 0);
    fs::rename(dir / "one.stl", dir / "lid.stl");
  }
  lines = text.wait_for(5);
  ASSERT_EQ(lines.size(), 5u);
  EXPECT_TRUE(contains(lines[4], "12 triangles, volume 1,")) << lines[4];

  // Ctrl-C: the watcher says so and returns 0.
  kill(getpid(), SIGINT);
  watcher.join();
  EXPECT_EQ(status, 0);
  lines = text.lines();
  ASSERT_EQ(lines.size(), 6u);
  EXPECT_TRUE(lines[5].ends_with("] stopped")) << lines[5];
  EXPECT_EQ(errors.lines().size(), 0u);
}

TEST(Progress, OneLineOnATerminalOnlyAndErasedBeforeTheResult) {
  test::TempDir dir;
  const fs::path script = dir / "holes.lua", out = dir / "holes.stl";
  test::write_file(
      script,
      "local plate = cube{20, 20, 2} - cylinder{h = 6, r = 2, fn = 16}:translate(5, 5, "
      "-2)\nreturn plate + cube(4):translate(30, 0, 0)\n");
  // As on a terminal, the line shown at once (it waits a second otherwise).
  const test::Outcome t = test::versor_cmd(
      {script.string(), "-o", out.string(), "--assume-terminal", "--progress-after", "0"});
  ASSERT_EQ(t.status, 0) << t.err;
  // (The engine takes the union and the difference inside it as one
  // arrangement: one boolean.)
  EXPECT_TRUE(t.err.starts_with("\r0 booleans done, now: union of 2 (")) << t.err;
  EXPECT_TRUE(contains(t.err, "\033[K\r1 boolean done (")) << t.err;
  EXPECT_TRUE(t.err.ends_with("\r\033[K")) << t.err;  // erased before the result
  EXPECT_EQ(std::count(t.err.begin(), t.err.end(), '\n'), 0);
  EXPECT_TRUE(t.out.starts_with("wrote " + out.string())) << t.out;
  // Not a terminal, or --quiet: nothing.
  EXPECT_EQ(test::versor_cmd({script.string(), "-o", out.string()}).err, "");
  EXPECT_EQ(test::versor_cmd({script.string(), "-o", out.string(), "--assume-terminal",
                              "--progress-after", "0", "--quiet"})
                .err,
            "");
  // An error comes after the erased line, on a line of its own.
  test::write_file(script, "local a = cube(1) + cube(2)\nreturn a - cube(5, true)\n");
  const test::Outcome e = test::versor_cmd({script.string(), "-o", (dir / "e.png").string(),
                                            "--assume-terminal", "--progress-after", "0"});
  EXPECT_EQ(e.status, 1);
  EXPECT_TRUE(contains(e.err, "\r\033[K" + script.string() + ":2: ")) << e.err;
}

}  // namespace
}  // namespace versor
