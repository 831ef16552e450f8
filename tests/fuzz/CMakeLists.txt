# Fuzzing the printer link's input side: the reply classifier and the line
# reader (drivers/link). Under clang with LAMINA_FUZZ=ON, fuzz_reply and
# fuzz_line_reader are libFuzzer programs (-fsanitize=fuzzer). With any
# compiler, test_fuzz_corpus replays every file of corpus/ through the same
# entry points as a regular CTest test (LABEL drivers), so CI runs the corpus
# even under g++.
option(LAMINA_FUZZ "Build libFuzzer targets (clang only)" OFF)

add_library(lamina_fuzz_entry_points STATIC fuzz_entry_points.cpp)
target_include_directories(lamina_fuzz_entry_points PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/../..)
target_link_libraries(lamina_fuzz_entry_points PUBLIC lamina_drivers_link)
lamina_apply_warnings(lamina_fuzz_entry_points)

add_executable(test_fuzz_corpus corpus_replay.cpp)
target_link_libraries(test_fuzz_corpus PRIVATE lamina_fuzz_entry_points)
lamina_apply_warnings(test_fuzz_corpus)
add_test(NAME fuzz_corpus_replay
  COMMAND test_fuzz_corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus/reply ${CMAKE_CURRENT_SOURCE_DIR}/corpus/line_reader)
set_tests_properties(fuzz_corpus_replay PROPERTIES LABELS drivers)

if(LAMINA_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(STATUS "LAMINA_FUZZ: libFuzzer needs clang; only the corpus replay is built")
  else()
    foreach(target reply line_reader)
      add_executable(fuzz_${target} fuzz_${target}.cpp)
      target_link_libraries(fuzz_${target} PRIVATE lamina_fuzz_entry_points)
      target_compile_options(fuzz_${target} PRIVATE -fsanitize=fuzzer,address,undefined)
      target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer,address,undefined)
    endforeach()
  endif()
endif()
