#include <malloc.h>
#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <iostream>
#include <string>

#include "runner.h"
#include "watchdog.h"

namespace {

// A large boolean writes a few hundred megabytes of fresh memory, and with
// 4 KiB pages one fault in four... (bench/models/sphere_grid.lua: 32 500 page
// faults and 0.80 s; with huge pages 4 700 faults and 0.63 s). glibc backs
// its heap with transparent huge pages only when its tunable says so, and
// reads tunables once, at start-up: so the command starts itself again with
// the tunable set, once. Not under valgrind (the second process would run
// outside it), and not when VERSOR_SMALL_PAGES is set.
void restart_with_huge_pages(char** argv) {
  if (std::getenv("VERSOR_SMALL_PAGES")) return;
  const char* preload = std::getenv("LD_PRELOAD");
  if (preload && std::strstr(preload, "vgpreload")) return;
  const char* tunables = std::getenv("GLIBC_TUNABLES");
  if (tunables && std::strstr(tunables, "glibc.malloc.hugetlb")) return;  // set already
  std::string value = "glibc.malloc.hugetlb=1";
  if (tunables && *tunables) value = std::string(tunables) + ":" + value;
  char self[4096];
  const ssize_t n = readlink("/proc/self/exe", self, sizeof self - 1);
  if (n <= 0) return;
  self[n] = '\0';
  if (setenv("GLIBC_TUNABLES", value.c_str(), 1) != 0) return;
  execv(self, argv);
  unsetenv("GLIBC_TUNABLES");  // (exec failed: carry on as we are)
  if (tunables) setenv("GLIBC_TUNABLES", tunables, 1);
}

}  // namespace

int main(int argc, char** argv) {
  restart_with_huge_pages(argv);
  // Booleans make and free large arrays over and over: keep freed memory in
  // the process instead of handing it back to the system and faulting it in
  // again (page faults were a tenth of an iterated boolean's time).
  // (32 MiB is the largest threshold glibc takes.)
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 512 << 20);
  versor::lua::enable_watchdog();  // this is the process (lua/watchdog.h)
  return versor::lua::main(argc, argv, std::cout, std::cerr);
}
