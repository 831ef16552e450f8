# Lamina: a printer-side slicing service that slices NURBS solids directly
# (point-based slicing) and streams G-code to a Marlin-family printer.
#
# Layout: core/ (pure computation), drivers/ (serial, USB, printer protocol,
# mock printer), daemon/ (laminad, laminactl, lamina), tests/, bench/.
cmake_minimum_required(VERSION 3.25)
project(lamina VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(LAMINA_WERROR "Treat warnings as errors" OFF)
option(LAMINA_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(LAMINA_CORE_ONLY "Build only core/ and its tests (used by the sanitizer build)" OFF)
option(LAMINA_WITH_OCCT "Build the STEP/IGES importer (OpenCASCADE)" ON)
option(LAMINA_BUILD_BENCH "Build the benchmarks" ON)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(LaminaTargets)
include(GNUInstallDirs)

find_package(nlohmann_json 3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(POLYCLIPPING REQUIRED IMPORTED_TARGET polyclipping)
find_package(Threads REQUIRED)

enable_testing()
include(GoogleTest)
find_package(GTest REQUIRED)

lamina_add_children(core)
if(NOT LAMINA_CORE_ONLY)
  pkg_check_modules(LIBSERIALPORT REQUIRED IMPORTED_TARGET libserialport)
  pkg_check_modules(LIBUSB REQUIRED IMPORTED_TARGET libusb-1.0)
  pkg_check_modules(LIBSYSTEMD IMPORTED_TARGET libsystemd)
  find_path(ASIO_INCLUDE_DIR asio.hpp REQUIRED)
  add_library(lamina_asio INTERFACE)
  target_include_directories(lamina_asio SYSTEM INTERFACE ${ASIO_INCLUDE_DIR})
  target_compile_definitions(lamina_asio INTERFACE ASIO_STANDALONE ASIO_NO_DEPRECATED)
  target_link_libraries(lamina_asio INTERFACE Threads::Threads)
  lamina_add_children(drivers)
  lamina_add_children(daemon)
endif()
lamina_add_test_pch()
lamina_add_children(tests)
if(LAMINA_BUILD_BENCH AND NOT LAMINA_CORE_ONLY)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    lamina_add_children(bench)
  endif()
endif()

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/packaging.cmake)
  include(${CMAKE_CURRENT_SOURCE_DIR}/packaging.cmake)
endif()
