// The command proper, loaded by the `versor` program (launcher.c) once the
// process runs with the settings it needs from its start.
#include <malloc.h>

#include <iostream>

#include <versor/io.h>

#include "runner.h"
#include "watchdog.h"

extern "C" [[gnu::visibility("default")]] int versor_cli_main(int argc, char** argv) {
  // Booleans make and free large arrays over and over: keep freed memory in
  // the process instead of handing it back to the system and faulting it in
  // again (page faults were a tenth of an iterated boolean's time).
  // (32 MiB is the largest threshold glibc takes.)
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 512 << 20);
  // And take address space from the system in large steps: a worker
  // thread's arena is a heap that glibc opens for reading and writing a few
  // pages at a time as it grows, and the worker's half of a boolean ran at
  // half speed in fresh memory (the plate's split stage 29 -> 14 ms; pages
  // untouched cost nothing).
  mallopt(M_TOP_PAD, 64 << 20);
  versor::lua::enable_watchdog();  // this is the process (lua/watchdog.h)
  // Ctrl-C or a kill during a write leaves no temporary file behind.
  versor::remove_temporaries_on_signal();
  return versor::lua::main(argc, argv, std::cout, std::cerr);
}
