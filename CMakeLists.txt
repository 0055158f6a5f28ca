cmake_minimum_required(VERSION 3.20)
project(Versor VERSION 0.1.0 LANGUAGES C CXX)  # (C: the launcher, lua/launcher.c)

option(VERSOR_BUILD_TESTS "Build the GoogleTest suite" ON)
option(VERSOR_BUILD_BENCH "Build the Google Benchmark programs in bench/" ON)
option(VERSOR_SANITIZE "Build with AddressSanitizer and UBSan" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# The build tree is laid out as an installed prefix is (bin/, and the shared
# libraries in lib/ or lib/<triplet>/), so that every program and library
# finds ours by one run path relative to itself, the same built and
# installed. CMake's own build run path is absolute and padded with ':' for
# rewriting at install, and the empty entry that leaves made the loader look
# for every library in the current folder first (a planted libm.so.6 there
# would have run inside build/bin/versor).
include(GNUInstallDirs)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR})
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR})
file(RELATIVE_PATH versor_bin_to_lib ${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}
     ${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR})
set(CMAKE_INSTALL_RPATH "$ORIGIN/${versor_bin_to_lib}" "$ORIGIN")
set(CMAKE_BUILD_WITH_INSTALL_RPATH ON)

# Warnings for our own targets only (CGAL's headers are not ours to fix).
# Options structs are meant to be filled partly ({.height = 2}) with the
# documented defaults for the rest, hence no missing-field-initializers.
add_library(versor_warnings INTERFACE)
target_compile_options(versor_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
                                                 -Wconversion -Wno-sign-conversion
                                                 -Wno-missing-field-initializers)
# GCC 12 reports -Wrestrict falsely on std::string operator+ chains at -O2
# (GCC bug 105651); the warning is off there only.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(versor_warnings INTERFACE -Wno-restrict)
endif()
# UBSan stops at its first report (-fno-sanitize-recover): by default it prints
# and goes on, and a test whose code hit undefined behaviour still passed.
# (UBSAN_OPTIONS=print_stacktrace=1 adds the stack to a report.)
if(VERSOR_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(PkgConfig REQUIRED)
pkg_check_modules(LUA REQUIRED IMPORTED_TARGET lua5.4-c++)
find_package(CGAL REQUIRED)
find_package(OpenMesh CONFIG REQUIRED)  # CONFIG: CGAL ships a FindOpenMesh that misses Debian's layout
find_package(CLI11 REQUIRED)
pkg_check_modules(POLYCLIPPING REQUIRED IMPORTED_TARGET polyclipping)
# 3MF: lib3mf reads (and validates) packages; libzip writes them.
pkg_check_modules(LIB3MF REQUIRED IMPORTED_TARGET lib3MF)
pkg_check_modules(LIBZIP REQUIRED IMPORTED_TARGET libzip)
# text(): fontconfig finds fonts, HarfBuzz shapes, FreeType reads outlines.
pkg_check_modules(FREETYPE REQUIRED IMPORTED_TARGET freetype2)
pkg_check_modules(HARFBUZZ REQUIRED IMPORTED_TARGET harfbuzz)
pkg_check_modules(FONTCONFIG REQUIRED IMPORTED_TARGET fontconfig)
# SVG import: tinyxml2 parses the XML (no DTD, no entity expansion).
pkg_check_modules(TINYXML2 REQUIRED IMPORTED_TARGET tinyxml2)
# libpng: -o model.png (kernel/render/png.cpp) and surface()'s PNG heightmaps.
pkg_check_modules(LIBPNG REQUIRED IMPORTED_TARGET libpng)

add_subdirectory(kernel)
add_subdirectory(lua)
include(cmake/install.cmake)  # cmake --install: the kernel, its headers, versor, versor.d.lua

if(VERSOR_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()

if(VERSOR_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
