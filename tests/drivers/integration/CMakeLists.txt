# The printer link against the mock printer through a real pty (issue 5's
# tests 2-6). The default run covers a representative subset of the noisy-line
# sweep; the full sweep (10,000 lines x seeds 1-20 x windows 1, 2, 4) is
# LABEL slow, split into six CTest tests (one per window and half of the
# seeds) so that `ctest -L slow -j6` runs them side by side: each waits on the
# emulated wire far more than it computes.
lamina_add_test_suite(test_drivers_integration LABEL drivers
  DEPS lamina_drivers_link lamina_drivers_transport lamina_drivers_mock)
foreach(window 1 2 4)
  foreach(half 1 2)
    if(half EQUAL 1)
      set(seeds 1 2 3 4 5 6 7 8 9 10)
    else()
      set(seeds 11 12 13 14 15 16 17 18 19 20)
    endif()
    set(filter "")
    foreach(seed IN LISTS seeds)
      string(APPEND filter "*FullSweep*/seed${seed}_window${window}_*:")
    endforeach()
    set(name drivers_integration_full_sweep_window${window}_seeds${half})
    add_test(NAME ${name}
      COMMAND test_drivers_integration --gtest_also_run_disabled_tests --gtest_filter=${filter})
    set_tests_properties(${name} PROPERTIES LABELS slow TIMEOUT 3600)
  endforeach()
endforeach()
