# Tests of the `lamina` command line, run as users run it: the built binary
# (${LAMINA_BINARY_DIR}/daemon/cli/lamina) started with popen, checking exit
# status and output. support/ holds the runner shared by the command tests.
lamina_add_test_suite(test_daemon_cli LABEL daemon DEPS lamina_core_model)
add_dependencies(test_daemon_cli lamina)
