// `versor test`, driven in-process through test_main on a project made in a
// temporary folder: verdicts, messages, --update, --junit, expect() and
// tolerance{}. Volumes are of cubes (side³), so the amounts are exact.
#include <versor/error.h>

#include <sstream>
#include <string>
#include <vector>

#include "cli.h"
#include "support.h"
#include "test_command.h"

namespace versor {
namespace {

namespace fs = std::filesystem;

using test::Outcome;

// A project folder with scripts/regression/ and models/, made the current
// folder for the test (as a user runs versor test from their project), so
// scripts are named as a user would type them. Lua shortens chunk names
// over 60 characters, so long temporary paths would not do.
class Project {
 public:
  Project() : saved_(fs::current_path()) {
    fs::create_directories(dir_.path() / "scripts/regression");
    fs::current_path(dir_.path());
  }
  ~Project() { fs::current_path(saved_); }
  Project(const Project&) = delete;
  Project& operator=(const Project&) = delete;

  void script(const std::string& name, const std::string& source) const {
    const fs::path p = fs::path("scripts/regression") / name;
    fs::create_directories(p.parent_path());
    test::write_file(p, source);
  }
  static fs::path reference(const std::string& name) {
    return fs::path("models/regression") / name;
  }
  static std::string path(const std::string& name) { return "scripts/regression/" + name; }
  // `versor test ARGS`, through the command's own entry point.
  static Outcome test(std::vector<std::string> args) {
    args.insert(args.begin(), "test");
    return test::versor_cmd(std::move(args));
  }

 private:
  test::TempDir dir_;
  fs::path saved_;
};

std::vector<std::string> lines(const std::string& s) {
  std::vector<std::string> out;
  std::istringstream in(s);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

TEST(TestCommand, ReferencePathMirrorsTheScriptPath) {
  EXPECT_EQ(lua::reference_path("/p/scripts/regression/gear.lua", "/p", "/p/models"),
            fs::path("/p/models/regression/gear.off"));
  EXPECT_EQ(lua::reference_path("/p/tests/parts/bracket.lua", "/p", "/p/models"),
            fs::path("/p/models/tests/parts/bracket.off"));
  EXPECT_EQ(lua::reference_path("/p/scripts/examples/sub/../knob.lua", "/p", "/p/models"),
            fs::path("/p/models/examples/knob.off"));
  EXPECT_THROW(lua::reference_path("/elsewhere/a.lua", "/p", "/p/models"), Error);
}

TEST(TestCommand, MissingReferenceFailsAndSaysHowToCreateIt) {
  Project p;
  p.script("cube.lua", "return cube(10)\n");
  const Outcome r = p.test({});
  EXPECT_EQ(r.status, 1);
  const std::string ref = "models/regression/cube.off";
  EXPECT_EQ(lines(r.out).at(0), "FAIL  " + p.path("cube.lua") + ": no reference " + ref +
                                    "; create it with: versor test --update " + p.path("cube.lua"));
  EXPECT_EQ(lines(r.out).at(1), "0 passed, 1 failed, 0 errors (0 expectations held)");
}

TEST(TestCommand, UpdateCreatesTheReferenceThenTheSuitePasses) {
  Project p;
  p.script("cube.lua", "return cube(10)\n");
  const Outcome created = p.test({"--update"});
  EXPECT_EQ(created.status, 0) << created.out << created.err;
  EXPECT_NE(created.out.find("PASS  " + p.path("cube.lua") + ": created "), std::string::npos)
      << created.out;
  EXPECT_NE(created.out.find("volume 1000, triangles 12"), std::string::npos) << created.out;
  ASSERT_TRUE(fs::exists(p.reference("cube.off")));

  const Outcome again = p.test({});
  EXPECT_EQ(again.status, 0) << again.out;
  EXPECT_EQ(again.out, "PASS  " + p.path("cube.lua") +
                           "\n1 passed, 0 failed, 0 errors (0 expectations held)\n");
}

// The acceptance story of the issue: a changed parameter fails exactly that
// script, naming the measure and the amount; --update rewrites only that
// reference and the suite passes again.
// A result equal to its reference still fails when an STL of it would be
// refused (issue 16: the suite keeps every result printable in float): a
// cube 1e-7 across is a valid solid in double, but admesh's normals of its
// triangles vanish in float (cross products under 1e-12).
TEST(TestCommand, AResultNoStlCanHoldFails) {
  Project p;
  p.script("speck.lua", "return cube(1e-7)\n");
  p.script("cube.lua", "return cube(10)\n");
  p.test({"--update"});
  ASSERT_TRUE(fs::exists(p.reference("speck.off")));
  const Outcome r = p.test({});
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(lines(r.out).at(0), "PASS  " + p.path("cube.lua"));
  EXPECT_EQ(lines(r.out).at(1), "FAIL  " + p.path("speck.lua") +
                                    ": as STL (float) it would be refused: 12 triangles whose "
                                    "normal a reader cannot compute in float (caps or needles "
                                    "thinner than its precision, or triangles too small; it "
                                    "would be 1 off), first near (3.33333e-08, 6.66667e-08, 0)");
  EXPECT_EQ(lines(r.out).at(2), "1 passed, 1 failed, 0 errors (0 expectations held)");
}

TEST(TestCommand, ChangedParameterFailsWithTheMeasureAndUpdateFixesIt) {
  Project p;
  p.script("block.lua", "local size = param('size', 10, 'side')\nreturn cube(size)\n");
  p.script("other.lua", "return cube{2, 3, 4}\n");
  ASSERT_EQ(p.test({"--update"}).status, 0);
  const std::string other_before = test::read_file(p.reference("other.off"));

  p.script("block.lua", "local size = param('size', 11, 'side')\nreturn cube(size)\n");
  const Outcome changed = p.test({});
  EXPECT_EQ(changed.status, 1);
  const auto out = lines(changed.out);
  ASSERT_EQ(out.size(), 3u) << changed.out;
  EXPECT_EQ(out[0].rfind("FAIL  " + p.path("block.lua") +
                             ": volume 1331 vs reference 1000 (+33.1 %, tolerance 1e-06 relative); "
                             "area 726 vs reference 600 (+21 %",
                         0),
            0u)
      << out[0];
  EXPECT_NE(out[0].find("hausdorff distance 1.73205"), std::string::npos)
      << out[0];  // the far corner
  EXPECT_EQ(out[1], "PASS  " + p.path("other.lua"));
  EXPECT_EQ(out[2], "1 passed, 1 failed, 0 errors (0 expectations held)");

  const Outcome updated = p.test({"--update"});
  EXPECT_EQ(updated.status, 0);
  EXPECT_NE(updated.out.find("PASS  " + p.path("block.lua") + ": updated " +
                             p.reference("block.off").generic_string() +
                             ": volume 1000 -> 1331 (+33.1 %), triangles 12 -> 12 (+0)"),
            std::string::npos)
      << updated.out;
  EXPECT_NE(updated.out.find("PASS  " + p.path("other.lua") + ": unchanged"), std::string::npos);
  EXPECT_EQ(test::read_file(p.reference("other.off")), other_before);  // untouched
  EXPECT_EQ(p.test({}).status, 0);
}

TEST(TestCommand, BrokenScriptIsAnErrorWithFileAndLine) {
  Project p;
  p.script("broken.lua", "local c = cube(1)\nreturn c + missing_function()\n");
  const Outcome r = p.test({p.path("broken.lua")});
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(lines(r.out).at(0), "ERROR " + p.path("broken.lua") +
                                    ":2: attempt to call a nil value (global 'missing_function')");
  EXPECT_EQ(lines(r.out).at(1), "0 passed, 0 failed, 1 errors (0 expectations held)");
}

TEST(TestCommand, ScriptReturningNothingIsAClearError) {
  Project p;
  p.script("nothing.lua", "local c = cube(1)\n");
  const Outcome r = p.test({});
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(lines(r.out).at(0),
            "ERROR " + p.path("nothing.lua") +
                ": the script returned nothing; a regression script must end with `return shape`");
}

TEST(TestCommand, ExpectationsAreCountedAndAFailingOneNamesTheLine) {
  Project p;
  p.script("good.lua",
           "local c = cube(10)\nexpect(c):volume(1000, 1e-9):genus(0):triangles(12)\nreturn c\n");
  p.script("bad.lua", "local c = cube(10)\nexpect(c):manifold()\n  :volume(999)\nreturn c\n");
  const Outcome r = p.test({"--update"});
  EXPECT_EQ(r.status, 1);
  const auto out = lines(r.out);
  ASSERT_EQ(out.size(), 3u) << r.out;
  // Lua gives a call chained over several lines the line where the chain
  // starts: the statement's line.
  EXPECT_EQ(out[0],
            "ERROR " + p.path("bad.lua") + ":2: expect: volume 1000, expected 999 ± 9.99e-07");
  EXPECT_EQ(out[1].rfind("PASS  " + p.path("good.lua") + " (3 expectations): created ", 0), 0u)
      << out[1];
  EXPECT_EQ(out[2], "1 passed, 0 failed, 1 errors (3 expectations held)");
  EXPECT_FALSE(fs::exists(p.reference("bad.off")));  // no reference from a failing script
}

// Each expectation's message, from the plain runner (expect() works in any
// script): the line, the measured value, what was expected.
TEST(TestCommand, EachFailingExpectationSaysWhatWasMeasured) {
  Project p;
  const std::pair<std::string, std::string> cases[] = {
      {"expect(cube(10)):volume(1000, 1e-6):volume(999.5, 0.25)",
       "expect: volume 1000, expected 999.5 ± 0.25"},
      {"expect(cube(2)):area(25)", "expect: area 24, expected 25 ± 2.5e-08"},
      {"expect(cube(2)):bounds({0, 0, 0}, {2, 2, 3}, 0.5)",
       "expect: bounds (0, 0, 0) to (2, 2, 2), expected (0, 0, 0) to (2, 2, 3) ± 0.5"},
      {"expect(torus{R = 5, r = 1, fn = 12}):genus(0)", "expect: genus 1, expected 0"},
      {"expect(cube(1)):triangles(20, 30)", "expect: triangles 12, expected 20 to 30"},
      {"expect(cube(1)):triangles(10)", "expect: triangles 12, expected 10"},
      {"expect(circle(3)):volume(1)",
       "expect: volume of a 2D shape (extrude it, or check its area or bounds)"},
      {"expect(square{2, 3}):area(6):bounds({0, 0}, {2, 3}):area(7, 0.5)",
       "expect: area 6, expected 7 ± 0.5"},
      {"expect(cube(1)):volume(1, -1)",
       "bad argument #2 to 'volume' (the tolerance must be a number >= 0)"},
      {"expect(42)", "bad argument #1 to 'expect' (versor.Shape expected, got number)"},
  };
  for (const auto& [code, message] : cases) {
    p.script("e.lua", "local s = cube(1)\n" + code + "\nreturn s\n");
    const Outcome r = test::versor_cmd({"scripts/regression/e.lua"});
    EXPECT_EQ(r.status, 1) << code;
    EXPECT_EQ(r.err.substr(0, r.err.find('\n')), "scripts/regression/e.lua:2: " + message) << code;
  }
  p.script("ok.lua",
           "local s = torus{R = 5, r = 1, fn = 12}\n"
           "expect(s):manifold():genus(1):triangles(200, 300)\nreturn s\n");
  EXPECT_EQ(test::versor_cmd({"scripts/regression/ok.lua"}).status, 0);
}

TEST(TestCommand, ScriptToleranceIsApplied) {
  Project p;
  p.script("loose.lua", "return cube(10)\n");
  ASSERT_EQ(p.test({"--update"}).status, 0);
  // 10.1³ is 3.03 % more; the box moves by 0.1 and so does the far corner
  // (0.1·√3 = 0.173).
  p.script("loose.lua",
           "tolerance{volume = 0.05, area = 0.05, bounds = 0.2, hausdorff = 0.2}\n"
           "return cube(10.1)\n");
  const Outcome within = p.test({});
  EXPECT_EQ(within.status, 0) << within.out;
  p.script("loose.lua",
           "tolerance{volume = 0.05, area = 0.05, bounds = 0.2, hausdorff = 0.1}\n"
           "return cube(10.1)\n");
  const Outcome beyond = p.test({});
  EXPECT_EQ(beyond.status, 1);
  EXPECT_NE(beyond.out.find(": hausdorff distance 0.173205 near "), std::string::npos)
      << beyond.out;
  EXPECT_NE(beyond.out.find("(tolerance 0.1)"), std::string::npos) << beyond.out;

  p.script("loose.lua", "tolerance{volume = -1}\nreturn cube(10)\n");
  EXPECT_NE(
      p.test({}).out.find("loose.lua:1: tolerance volume must be a finite number >= 0, got -1"),
      std::string::npos);
}

TEST(TestCommand, ManyScriptsInParallelReportInOrderAndWriteJUnit) {
  Project p;
  for (int i = 0; i < 8; ++i)
    p.script("s" + std::to_string(i) + ".lua", "return cube(" + std::to_string(i + 1) + ")\n");
  p.script("sub/broken.lua", "error('boom')\n");
  ASSERT_EQ(p.test({"--update", "-j", "4"}).status, 1);
  fs::remove(p.reference("s3.off"));
  const std::string junit = "report.xml";
  const Outcome r = p.test({"-j", "4", "--junit", junit});
  EXPECT_EQ(r.status, 1);
  const auto out = lines(r.out);
  ASSERT_EQ(out.size(), 10u) << r.out;
  for (int i = 0; i < 8; ++i) {
    const std::string verdict = i == 3 ? "FAIL  " : "PASS  ";
    EXPECT_EQ(out[i].rfind(verdict + p.path("s" + std::to_string(i) + ".lua"), 0), 0u) << out[i];
  }
  EXPECT_EQ(out[8], "ERROR " + p.path("sub/broken.lua") + ":1: boom");
  EXPECT_EQ(out[9], "7 passed, 1 failed, 1 errors (0 expectations held)");

  const std::string xml = test::read_file(junit);
  EXPECT_EQ(
      xml.rfind("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites name=\"versor test\" "
                "tests=\"9\" failures=\"1\" errors=\"1\"",
                0),
      0u)
      << xml;
  EXPECT_NE(xml.find("<failure message=\"no reference "), std::string::npos);
  EXPECT_NE(xml.find("<error message=\"" + p.path("sub/broken.lua") + ":1: boom\">"),
            std::string::npos);
  EXPECT_NE(xml.find("stack traceback:"), std::string::npos);  // the whole story in the details
}

// A limit's message names a flag versor test itself takes (the runner's).
TEST(TestCommand, LimitsAreTheRunnersFlags) {
  Project p;
  p.script("spin.lua", "while true do end\n");
  const Outcome r = p.test({"--max-instructions", "100000"});
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(lines(r.out).at(0), "ERROR " + p.path("spin.lua") +
                                    ":1: instruction limit of 100000 reached (raise it with "
                                    "--max-instructions)");
}

TEST(TestCommand, BadCommandLineUse) {
  Project p;
  EXPECT_EQ(p.test({}).status, 2);  // no scripts
  EXPECT_EQ(p.test({"/no/such/folder"}).status, 2);
  const Outcome elsewhere = p.test({"--root", "scripts"});
  EXPECT_EQ(elsewhere.status, 2);
  EXPECT_EQ(elsewhere.err.rfind("versor test: there is no scripts/scripts/regression/ here; ", 0),
            0u)
      << elsewhere.err;
  EXPECT_EQ(p.test({"-j", "0"}).status, 2);
  // scripts/regression/a.lua and regression/a.lua both map to models/regression/a.off.
  p.script("a.lua", "return cube(1)\n");
  fs::create_directories("regression");
  test::write_file("regression/a.lua", "return cube(2)\n");
  const Outcome shared = p.test({"scripts/regression", "regression"});
  EXPECT_EQ(shared.status, 2);
  EXPECT_EQ(shared.err,
            "versor test: regression/a.lua and scripts/regression/a.lua would share the "
            "reference models/regression/a.off\n");
}

}  // namespace
}  // namespace versor
