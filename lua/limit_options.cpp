#include "limit_options.h"

#include <cstddef>

namespace versor::lua {

LimitOptions::LimitOptions(CLI::App& app, Limits& limits)
    : limits_(limits),
      memory_mib_(static_cast<double>(limits.memory >> 20)),
      print_mib_(static_cast<double>(limits.printed >> 20)),
      geometry_mib_(static_cast<double>(limits.geometry >> 20)) {
  auto* group = app.add_option_group("limits", "for untrusted scripts");
  group->add_option("--max-instructions", limits.instructions, "Lua instructions")
      ->capture_default_str();
  group->add_option("--max-memory", memory_mib_, "Lua memory in MiB")
      ->capture_default_str()
      ->check(CLI::Range(1.0, 1048576.0));
  group->add_option("--max-seconds", limits.seconds, "wall time, geometry included")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  group->add_option("--max-triangles", limits.triangles, "triangles written, all files together")
      ->capture_default_str();
  group->add_option("--max-depth", limits.depth, "Lua call depth")
      ->capture_default_str()
      ->check(CLI::Range(10, 1'000'000));
  group
      ->add_option("--max-geometry", geometry_mib_,
                   "memory the script's shapes may hold (meshes, tree nodes), in MiB")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1048576.0));
  group->add_option("--max-print", print_mib_, "bytes print() may write, in MiB")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1048576.0));
  app.add_option("--engine", engine_,
                 "exact boolean engine: plane (Versor's own) or cgal (CGAL's corefinement, the "
                 "reference it is tested against)")
      ->capture_default_str()
      ->check(CLI::IsMember({"plane", "cgal"}));
}

void LimitOptions::apply() const {
  limits_.memory = static_cast<std::size_t>(memory_mib_ * 1024 * 1024);
  limits_.printed = static_cast<std::size_t>(print_mib_ * 1024 * 1024);
  limits_.geometry = static_cast<std::size_t>(geometry_mib_ * 1024 * 1024);
  limits_.engine = engine_ == "cgal" ? Budget::Engine::Cgal : Budget::Engine::Plane;
}

}  // namespace versor::lua
