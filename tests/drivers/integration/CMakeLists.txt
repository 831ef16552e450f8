# The printer link against the mock printer through a real pty (issue 5's
# tests 2-6). The default run covers a representative subset of the noisy-line
# sweep; the full sweep (seeds 1-20 x windows 1, 2, 4) is the CTest test
# drivers_integration_full_sweep with LABEL slow.
lamina_add_test_suite(test_drivers_integration LABEL drivers
  DEPS lamina_drivers_link lamina_drivers_transport lamina_drivers_mock)
add_test(NAME drivers_integration_full_sweep
  COMMAND test_drivers_integration --gtest_also_run_disabled_tests --gtest_filter=*FullSweep*)
set_tests_properties(drivers_integration_full_sweep PROPERTIES LABELS slow TIMEOUT 3600)
