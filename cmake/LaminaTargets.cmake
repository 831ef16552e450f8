# Helpers that keep each folder's CMakeLists.txt to a few lines.
#
#   lamina_add_children(DIR)          add every immediate subfolder of DIR that has
#                                     a CMakeLists.txt (recursively, folder by folder)
#   lamina_add_library(NAME [DEPS ...])
#                                     a static library from the *.cpp files of the
#                                     current folder; includes are rooted at the repo
#   lamina_add_test_pch()             the precompiled header every test suite shares
#                                     (call once, before the first suite)
#   lamina_add_test_suite(NAME LABEL L [DEPS ...])
#                                     one GoogleTest executable from the *_test.cpp
#                                     files of the current folder, registered with CTest
#   lamina_add_executable(NAME [DEPS ...])
#                                     a program from the *.cpp files of the current folder

function(lamina_add_children dir)
  if(IS_ABSOLUTE "${dir}")
    set(abs "${dir}")
  else()
    set(abs "${CMAKE_CURRENT_SOURCE_DIR}/${dir}")
  endif()
  if(EXISTS "${abs}/CMakeLists.txt")
    add_subdirectory("${abs}")
    return()
  endif()
  file(GLOB children LIST_DIRECTORIES true "${abs}/*")
  list(SORT children)
  foreach(child IN LISTS children)
    if(IS_DIRECTORY "${child}")
      lamina_add_children("${child}")
    endif()
  endforeach()
endfunction()

function(lamina_apply_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                         -Wno-sign-conversion)
  if(LAMINA_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
  if(LAMINA_SANITIZE)
    # GCC 12's -Wrestrict, -Wstringop-* and -Wmaybe-uninitialized misfire in the standard library once the
    # sanitizers instrument it; the sanitizers themselves check those accesses.
    target_compile_options(${target} PRIVATE -fsanitize=address,undefined -fno-omit-frame-pointer
                           -fno-sanitize-recover=undefined -Wno-restrict -Wno-stringop-overflow
                           -Wno-stringop-overread -Wno-maybe-uninitialized)
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
  endif()
endfunction()

function(lamina_add_library name)
  cmake_parse_arguments(ARG "" "" "DEPS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
  add_library(${name} STATIC ${sources})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PUBLIC ${ARG_DEPS})
  lamina_apply_warnings(${name})
  if(LAMINA_SANITIZE)
    target_link_options(${name} INTERFACE -fsanitize=address,undefined)
  endif()
endfunction()

function(lamina_add_executable name)
  cmake_parse_arguments(ARG "" "" "DEPS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
  add_executable(${name} ${sources})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS})
  lamina_apply_warnings(${name})
  install(TARGETS ${name} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endfunction()

# What every test suite is compiled with: the same flags and definitions for
# all, so that they can share one precompiled header (lamina_test_pch below).
function(lamina_apply_test_settings target)
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${target} PRIVATE
    LAMINA_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    LAMINA_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared"
    LAMINA_BINARY_DIR="${PROJECT_BINARY_DIR}")
  lamina_apply_warnings(${target})
  # Precompiled, the standard headers lose their system-header shelter, and GCC 12
  # at -O3 reports its known false positives inside std::string (GCC bug 105651
  # and friends) at test lines; the library code keeps these warnings.
  target_compile_options(${target} PRIVATE -Wno-array-bounds -Wno-stringop-overflow
                         -Wno-stringop-overread -Wno-restrict)
endfunction()

# GoogleTest and the standard headers are most of what a test file parses:
# precompiled they cut its compile time to about a third. One header, made
# once by this small library, serves every suite (a header per suite cost
# about 7 s of CPU each). nlohmann/json stays out: in a PCH it costs more
# instantiation than it saves.
function(lamina_add_test_pch)
  add_library(lamina_test_pch STATIC ${PROJECT_SOURCE_DIR}/cmake/test_pch.cpp)
  target_link_libraries(lamina_test_pch PRIVATE GTest::gtest)
  lamina_apply_test_settings(lamina_test_pch)
  target_precompile_headers(lamina_test_pch PRIVATE <gtest/gtest.h> <algorithm> <chrono> <cmath>
                            <filesystem> <fstream> <functional> <map> <memory> <numbers>
                            <optional> <sstream> <string> <vector>)
endfunction()

function(lamina_add_test_suite name)
  cmake_parse_arguments(ARG "" "LABEL" "DEPS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp")
  file(GLOB support CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp")
  add_executable(${name} ${sources} ${support})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gtest_main)
  lamina_apply_test_settings(${name})
  target_precompile_headers(${name} REUSE_FROM lamina_test_pch)
  gtest_discover_tests(${name} PROPERTIES LABELS "${ARG_LABEL}" DISCOVERY_TIMEOUT 60)
endfunction()
