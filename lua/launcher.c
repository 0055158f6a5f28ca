// The `versor` program: the C library only. It starts itself again with
// glibc's huge-page tunable set, then loads the command proper
// (libversor_cli, lua/cli.cpp) and runs it.
//
// A large boolean writes a few hundred megabytes of fresh memory, and with
// 4 KiB pages one fault in four... (bench/models/sphere_grid.lua: 32 500 page
// faults and 0.80 s; with huge pages 4 700 faults and 0.63 s). glibc backs
// its heap with transparent huge pages only when its tunable says so, and
// reads tunables once, at start-up: hence the second start. This program
// loads nothing but the C library, so the first start costs about a
// millisecond; when the command itself started again, it had loaded its
// thirty libraries (CGAL's, Lua, lib3mf, ...) first: 12 ms a run
// (`perf stat -r 30` on a one-cube script: 29.1 ms against 17.5 ms).
//
// Not started again under valgrind (the second process would run outside
// it: the command is loaded in this one instead), nor when
// VERSOR_SMALL_PAGES is set.
#define _GNU_SOURCE
#include <dlfcn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#if !defined(VERSOR_CLI_LIBRARY) || !defined(VERSOR_CLI_FROM_BIN)
#error "VERSOR_CLI_LIBRARY, VERSOR_CLI_FROM_BIN: the command's library (lua/CMakeLists.txt)"
#endif

static const char kTunable[] = "glibc.malloc.hugetlb=1";

static void restart_with_huge_pages(char** argv) {
  if (getenv("VERSOR_SMALL_PAGES")) return;
  const char* preload = getenv("LD_PRELOAD");
  if (preload && strstr(preload, "vgpreload")) return;
  const char* tunables = getenv("GLIBC_TUNABLES");
  if (tunables && strstr(tunables, "glibc.malloc.hugetlb")) return;  // set already
  char value[4096];
  const int n = tunables && *tunables ? snprintf(value, sizeof value, "%s:%s", tunables, kTunable)
                                      : snprintf(value, sizeof value, "%s", kTunable);
  if (n < 0 || (size_t)n >= sizeof value) return;
  char self[4096];
  const ssize_t len = readlink("/proc/self/exe", self, sizeof self - 1);
  if (len <= 0) return;
  self[len] = '\0';
  char* before = tunables ? strdup(tunables) : NULL;
  if (setenv("GLIBC_TUNABLES", value, 1) != 0) {
    free(before);
    return;
  }
  execv(self, argv);
  // (exec failed: carry on as we are)
  if (before)
    setenv("GLIBC_TUNABLES", before, 1);
  else
    unsetenv("GLIBC_TUNABLES");
  free(before);
}

// The command's library by its path from this program's folder (the build
// tree and an installed prefix are laid out alike, CMakeLists.txt), else by
// its name on the run path. (A dlopen by name alone searches the run path of
// whoever calls it, and under AddressSanitizer that is its interceptor.)
static void* load_command(void) {
  char path[4096];
  const ssize_t len = readlink("/proc/self/exe", path, sizeof path - 1);
  if (len > 0) {
    path[len] = '\0';
    char* slash = strrchr(path, '/');
    if (slash && (size_t)(slash - path) + 1 + sizeof VERSOR_CLI_FROM_BIN <= sizeof path) {
      strcpy(slash + 1, VERSOR_CLI_FROM_BIN);
      void* cli = dlopen(path, RTLD_LAZY | RTLD_LOCAL);
      if (cli) return cli;
    }
  }
  return dlopen(VERSOR_CLI_LIBRARY, RTLD_LAZY | RTLD_LOCAL);
}

int main(int argc, char** argv) {
  restart_with_huge_pages(argv);
  void* cli = load_command();
  if (!cli) {
    const char* why = dlerror();
    fprintf(stderr, "versor: cannot load the command's library: %s\n", why ? why : "?");
    return 1;
  }
  int (*run)(int, char**) = NULL;
  *(void**)&run = dlsym(cli, "versor_cli_main");
  if (!run) {
    fprintf(stderr, "versor: %s has no versor_cli_main\n", VERSOR_CLI_LIBRARY);
    return 1;
  }
  return run(argc, argv);
}
