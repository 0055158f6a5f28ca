// `versor test` (test_command.h): collecting scripts, a thread pool that runs
// them through run_script, the comparison with each reference, the report.
#include "test_command.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <map>
#include <mutex>
#include <new>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <versor/error.h>
#include <versor/eval.h>
#include <versor/export.h>
#include <versor/io.h>
#include <versor/parallel.h>
#include <versor/regress.h>

#include "limit_options.h"
#include "script.h"

namespace versor::lua {
namespace fs = std::filesystem;

namespace {

struct Settings {
  std::vector<std::string> paths;
  bool update = false;
  std::string junit;
  unsigned jobs = 0;  // 0: the available cores
  std::string root = ".";
  Limits limits;  // of each script; the time limit also covers evaluating its result
};

enum class Verdict { Pass, Fail, Error };

// One script's outcome. `summary` is the text after the verdict on the
// script's line; `details` the whole story (a traceback), for JUnit.
struct Outcome {
  Verdict verdict = Verdict::Error;
  std::string summary;
  std::string details;
  std::string printed;  // what the script print()ed
  std::size_t expectations = 0;
  double seconds = 0;
};

struct Job {
  fs::path script;     // as the user would type it, relative to the current folder
  fs::path reference;  // likewise
};

std::string first_line(const std::string& s) {
  return s.substr(0, s.find('\n'));
}

std::string signed_percent(double from, double to) {
  char buf[48];
  if (from == 0) return to == 0 ? "+0 %" : "new";
  std::snprintf(buf, sizeof buf, "%+.3g %%", 100 * (to - from) / std::fabs(from));
  return buf;
}

// The meshes of all returned shapes, as one mesh (not united: several
// returned parts are compared together, part by part in order).
Mesh result_mesh(const std::vector<NamedShape>& shapes, const Budget& budget) {
  Mesh all;
  for (const NamedShape& s : shapes) {
    if (s.shape.dim() == Dim::Two) {
      fail(ErrorCode::InvalidArgument, "the script returned a 2D shape" +
                                           (s.name.empty() ? "" : " '" + s.name + "'") +
                                           "; extrude it (linear_extrude) to test it");
    }
    const Mesh m = to_mesh(s.shape, budget);
    const auto base = static_cast<std::uint32_t>(all.vertices.size());
    all.vertices.insert(all.vertices.end(), m.vertices.begin(), m.vertices.end());
    for (const Triangle& t : m.triangles)
      all.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
  }
  if (all.triangles.empty()) {
    fail(ErrorCode::Geometry, "the script's result is empty (no triangles): nothing to compare");
  }
  return all;
}

// What an STL of each returned shape would be refused for ("" if nothing):
// the export contract at float precision (round_for_export, check_printable:
// closed, no sliver whose normal a reader computes wrongly), so the suite
// keeps every regression result printable as well as equal to its reference.
std::string float_refusal(const std::vector<NamedShape>& shapes, const Budget& budget) {
  for (const NamedShape& s : shapes) {
    try {
      RoundingRepair repair;
      const Mesh m = round_for_export(to_mesh(s.shape, budget), Precision::Float, &repair, budget);
      check_printable(m, Precision::Float, repair, budget);
    } catch (const Error& e) {
      if (e.code() == ErrorCode::Limit) throw;
      return std::string("as STL (float) ") + (s.name.empty() ? "" : "'" + s.name + "' ") +
             "it would be refused: " + e.what();
    }
  }
  return "";
}

// The reference is written as any export is (export_parts: evaluated under
// the script's budget, checked, written atomically), its parts one after
// another in one OFF.
void write_reference(const fs::path& path, const ScriptResult& r) {
  if (path.has_parent_path()) fs::create_directories(path.parent_path());
  ExportOptions options;
  options.budget = r.budget;
  export_parts(path, r.shapes, options);
}

std::string describe_update(const MeshMeasures& before, const MeshMeasures& after) {
  return "volume " + format_number(before.volume) + " -> " + format_number(after.volume) + " (" +
         signed_percent(before.volume, after.volume) + "), triangles " +
         std::to_string(before.triangles) + " -> " + std::to_string(after.triangles) + " (" +
         (after.triangles >= before.triangles ? "+" : "-") +
         std::to_string(after.triangles >= before.triangles ? after.triangles - before.triangles
                                                            : before.triangles - after.triangles) +
         ")";
}

// `details` defaults to the summary.
Outcome verdict(Verdict v, std::string summary, std::string details = {}) {
  Outcome o;
  o.verdict = v;
  o.details = details.empty() ? summary : std::move(details);
  o.summary = std::move(summary);
  return o;
}

// Runs one script and compares (or, with --update, rewrites) its reference.
Outcome check(const Job& job, bool update, const Limits& limits) {
  std::ostringstream printed;
  ScriptOptions options;
  options.script = job.script;
  options.out = &printed;
  options.limits = limits;
  const ScriptResult r = run_script(options);
  const std::string shown = job.script.generic_string();
  if (!r.ok) {
    // Messages name the script already ("file.lua:LINE: ..."); say it once.
    const std::string head = first_line(r.error);
    return verdict(Verdict::Error, head.rfind(shown, 0) == 0 ? head : shown + ": " + head, r.error);
  }
  if (r.shapes.empty()) {
    return verdict(Verdict::Error,
                   shown +
                       ": the script returned nothing; a regression script must end with "
                       "`return shape`");
  }

  // The returned shapes are evaluated here, after the run, within the
  // script's own budget, so the time limit covers a runaway boolean too.
  const Mesh actual = result_mesh(r.shapes, r.budget);
  const Tolerance tolerance = r.testing.tolerance.value_or(Tolerance{});
  const std::string ref = job.reference.generic_string();
  std::optional<Mesh> reference;
  std::string unreadable;
  if (fs::exists(job.reference)) {
    try {
      ReadLimits reading;
      reading.budget = r.budget;  // the reference is read and compared within it too
      reference = read_mesh_file(job.reference, reading);
    } catch (const Error& e) {
      if (e.code() == ErrorCode::Limit) throw;
      unreadable = e.what();
    }
  }

  Outcome o;
  if (reference) {
    const Comparison c = compare(*reference, actual, tolerance, r.budget);
    if (c.ok()) {
      o = verdict(Verdict::Pass, update ? "unchanged" : "");
    } else if (update) {
      write_reference(job.reference, r);
      o = verdict(Verdict::Pass,
                  "updated " + ref + ": " + describe_update(measure(*reference), measure(actual)));
    } else {
      o = verdict(Verdict::Fail, c.describe_failures());
    }
  } else if (update) {
    write_reference(job.reference, r);
    const MeshMeasures m = measure(actual);
    o = verdict(Verdict::Pass, "created " + ref + ": volume " + format_number(m.volume) +
                                   ", triangles " + std::to_string(m.triangles));
  } else if (!unreadable.empty()) {
    o = verdict(Verdict::Fail, "the reference cannot be read (" + unreadable +
                                   "); rewrite it with: versor test --update " + shown);
  } else {
    o = verdict(Verdict::Fail,
                "no reference " + ref + "; create it with: versor test --update " + shown);
  }
  if (o.verdict == Verdict::Pass) {
    if (const std::string refused = float_refusal(r.shapes, r.budget); !refused.empty())
      o = verdict(Verdict::Fail, refused);
  }
  o.expectations = r.testing.expectations;
  o.printed = printed.str();
  return o;
}

Outcome check_guarded(const Job& job, bool update, const Limits& limits) {
  const auto start = std::chrono::steady_clock::now();
  Outcome o;
  try {
    o = check(job, update, limits);
  } catch (const Error& e) {
    o = verdict(Verdict::Error, located(e, job.script.generic_string()));
  } catch (const std::bad_alloc&) {
    o = verdict(Verdict::Error, job.script.generic_string() + ": out of memory");
  } catch (const std::exception& e) {
    o = verdict(Verdict::Error, job.script.generic_string() + ": " + e.what());
  }
  o.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return o;
}

// Every *.lua under the folders (following links to folders; not inside a
// folder named lib, which holds modules) and every file named, sorted, once each. Empty and a
// message in `problem` on a bad path.
std::vector<fs::path> collect(const std::vector<std::string>& paths, std::string& problem) {
  std::vector<fs::path> found;
  for (const std::string& arg : paths) {
    const fs::path p = fs::path(arg).lexically_normal();
    std::error_code ec;
    if (fs::is_directory(p, ec)) {
      const auto opts = fs::directory_options::follow_directory_symlink |
                        fs::directory_options::skip_permission_denied;
      for (fs::recursive_directory_iterator it(p, opts, ec), end; !ec && it != end;
           it.increment(ec)) {
        // A folder named lib holds require() modules, not test scripts.
        if (it->is_directory(ec) && it->path().filename() == "lib") {
          it.disable_recursion_pending();
          continue;
        }
        if (it->is_regular_file(ec) && it->path().extension() == ".lua")
          found.push_back(it->path().lexically_normal());
      }
      if (ec) {
        problem = arg + ": " + ec.message();
        return {};
      }
    } else if (fs::is_regular_file(p, ec) && p.extension() == ".lua") {
      found.push_back(p);
    } else {
      problem = arg + " is neither a folder nor a .lua script";
      return {};
    }
  }
  std::sort(found.begin(), found.end());
  found.erase(std::unique(found.begin(), found.end()), found.end());
  if (found.empty()) problem = "no *.lua scripts found";
  return found;
}

const char* verdict_name(Verdict v) {
  switch (v) {
    case Verdict::Pass:
      return "PASS ";
    case Verdict::Fail:
      return "FAIL ";
    case Verdict::Error:
      return "ERROR";
  }
  return "";
}

std::string line_for(const Job& job, const Outcome& o) {
  std::string s = std::string(verdict_name(o.verdict)) + " ";
  if (o.verdict == Verdict::Error) return s + o.summary;  // names the script itself
  s += job.script.generic_string();
  if (o.expectations > 0) {
    s += " (" + std::to_string(o.expectations) +
         (o.expectations == 1 ? " expectation)" : " expectations)");
  }
  if (!o.summary.empty()) s += ": " + o.summary;
  return s;
}

std::string seconds_text(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", s);
  return buf;
}

void write_junit(const fs::path& path, const std::vector<Job>& jobs,
                 const std::vector<Outcome>& outcomes, std::size_t failures, std::size_t errors) {
  double total = 0;
  for (const Outcome& o : outcomes) total += o.seconds;
  const std::string counts = " tests=\"" + std::to_string(jobs.size()) + "\" failures=\"" +
                             std::to_string(failures) + "\" errors=\"" + std::to_string(errors) +
                             "\" time=\"" + seconds_text(total) + "\"";
  std::string x = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  x += "<testsuites name=\"versor test\"" + counts + ">\n";
  x += "  <testsuite name=\"versor test\"" + counts + ">\n";
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    const Outcome& o = outcomes[i];
    const std::string name = jobs[i].script.generic_string();
    std::string classname = jobs[i].script.parent_path().generic_string();
    std::replace(classname.begin(), classname.end(), '/', '.');
    x += "    <testcase name=\"" + xml_escaped(name) + "\" classname=\"" + xml_escaped(classname) +
         "\" file=\"" + xml_escaped(name) + "\" assertions=\"" + std::to_string(o.expectations) +
         "\" time=\"" + seconds_text(o.seconds) + "\">\n";
    if (o.verdict != Verdict::Pass) {
      const char* tag = o.verdict == Verdict::Fail ? "failure" : "error";
      x += std::string("      <") + tag + " message=\"" + xml_escaped(first_line(o.summary)) +
           "\">" + xml_escaped(o.details) + "</" + tag + ">\n";
    }
    if (!o.printed.empty()) x += "      <system-out>" + xml_escaped(o.printed) + "</system-out>\n";
    x += "    </testcase>\n";
  }
  x += "  </testsuite>\n</testsuites>\n";
  write_file_atomically(path, [&](std::ostream& f) { f << x; });
}

}  // namespace

fs::path reference_path(const fs::path& script, const fs::path& root, const fs::path& models) {
  const fs::path rel = fs::absolute(script).lexically_normal().lexically_relative(
      fs::absolute(root).lexically_normal());
  if (rel.empty() || *rel.begin() == "..") {
    fail(ErrorCode::InvalidArgument, script.generic_string() + " is outside the project folder " +
                                         root.generic_string() +
                                         " (run versor test there, or give --root)");
  }
  fs::path tail;
  auto it = rel.begin();
  if (*it == "scripts" && std::next(it) != rel.end()) ++it;
  for (; it != rel.end(); ++it) tail /= *it;
  return (models / tail).replace_extension(".off");
}

int test_main(int argc, const char* const* argv, std::ostream& out, std::ostream& err) {
  Settings s;
  CLI::App app{
      "Runs regression scripts, each in a fresh Lua state and in parallel, and compares the "
      "shape each returns with its reference mesh in models/ (volume, area, bounds, triangles, "
      "genus, manifoldness, Hausdorff distance; tolerances from tolerance{...})."};
  app.name("versor test");
  app.add_option("paths", s.paths,
                 "folders (searched for *.lua) and scripts; default: scripts/regression");
  app.add_flag("--update", s.update,
               "write the references of the scripts run that are missing or no longer pass");
  app.add_option("--junit", s.junit, "also write a JUnit XML report to this file");
  app.add_option("-j,--jobs", s.jobs, "scripts run at once (default and most: the available cores)")
      ->check(CLI::PositiveNumber);
  app.add_option("--root", s.root,
                 "the project folder, holding models/ (default: the current folder)")
      ->check(CLI::ExistingDirectory);
  const LimitOptions limit_options(app, s.limits);  // each script's
  try {
    app.parse(argc - 1, argv + 1);
    limit_options.apply();
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) {
      app.exit(e, out, err);
      return 0;
    }
    err << "versor test: " << e.what() << "\nRun 'versor test --help' for usage.\n";
    return 2;
  }
  if (s.paths.empty()) {
    const fs::path folder = (fs::path(s.root) / "scripts/regression").lexically_normal();
    if (!fs::is_directory(folder)) {
      err << "versor test: there is no " << folder.generic_string()
          << "/ here; run versor test in your project's folder (or give --root), or name the "
             "folders and scripts to run\n";
      return 2;
    }
    s.paths.push_back(folder.string());
  }

  std::string problem;
  const std::vector<fs::path> scripts = collect(s.paths, problem);
  if (scripts.empty()) {
    err << "versor test: " << problem << '\n';
    return 2;
  }
  std::vector<Job> jobs;
  for (const fs::path& p : scripts) {
    try {
      jobs.push_back(
          {p, reference_path(p, s.root, fs::path(s.root) / "models").lexically_normal()});
    } catch (const Error& e) {
      err << "versor test: " << e.what() << '\n';
      return 2;
    }
  }

  // Two scripts on one reference would overwrite each other's.
  std::map<fs::path, std::size_t> owner;
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    const auto [it, fresh] = owner.emplace(fs::absolute(jobs[i].reference).lexically_normal(), i);
    if (!fresh) {
      err << "versor test: " << jobs[it->second].script.generic_string() << " and "
          << jobs[i].script.generic_string() << " would share the reference "
          << jobs[i].reference.generic_string() << '\n';
      return 2;
    }
  }

  // Scripts run on the shared thread pool (versor/parallel.h), which the
  // kernel's own parallel work inside them shares: never more threads than
  // cores. Each line is printed, in script order, as soon as its script and
  // all before it are done, so the output is deterministic.
  std::vector<Outcome> outcomes(jobs.size());
  std::vector<bool> done(jobs.size(), false);
  std::mutex mutex;
  std::size_t printed = 0, passed = 0, failed = 0, errors = 0, expectations = 0;
  auto report = [&](std::size_t i, Outcome o) {
    const std::lock_guard lock(mutex);
    outcomes[i] = std::move(o);
    done[i] = true;
    for (; printed < jobs.size() && done[printed]; ++printed) {
      const Outcome& r = outcomes[printed];
      out << line_for(jobs[printed], r) << '\n' << std::flush;
      expectations += r.expectations;
      switch (r.verdict) {
        case Verdict::Pass:
          ++passed;
          break;
        case Verdict::Fail:
          ++failed;
          break;
        case Verdict::Error:
          ++errors;
          break;
      }
    }
  };
  parallel_for(
      jobs.size(), [&](std::size_t i) { report(i, check_guarded(jobs[i], s.update, s.limits)); },
      Budget{}, s.jobs);

  out << passed << " passed, " << failed << " failed, " << errors << " errors (" << expectations
      << (expectations == 1 ? " expectation" : " expectations") << " held)\n";
  if (!s.junit.empty()) {
    try {
      write_junit(s.junit, jobs, outcomes, failed, errors);
    } catch (const Error& e) {
      err << "versor test: " << e.what() << '\n';
      return 1;
    }
  }
  return failed + errors > 0 ? 1 : 0;
}

}  // namespace versor::lua
