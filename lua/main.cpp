#include <malloc.h>

#include <iostream>

#include "runner.h"

int main(int argc, char** argv) {
  // Booleans make and free large arrays over and over: keep freed memory in
  // the process instead of handing it back to the system and faulting it in
  // again (page faults were a tenth of an iterated boolean's time).
  // (32 MiB is the largest threshold glibc takes.)
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 512 << 20);
  return versor::lua::main(argc, argv, std::cout, std::cerr);
}
