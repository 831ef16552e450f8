# The G-code stage's tests. The end-to-end test through the real slicer
# (print_job_slicer_test.cpp) also needs the slicer and the example models.
lamina_add_test_suite(test_core_gcode LABEL core DEPS lamina_core_gcode lamina_core_slice lamina_core_model)
