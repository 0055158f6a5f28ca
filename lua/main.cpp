#include <iostream>

#include "runner.h"

int main(int argc, char** argv) {
  return versor::lua::main(argc, argv, std::cout, std::cerr);
}
