# End-to-end tests: real processes (lamina mock-printer on a pty, laminad,
# laminactl) talking through the control socket and the pty.
lamina_add_test_suite(test_e2e LABEL e2e DEPS lamina_daemon_job lamina_daemon_control lamina_core nlohmann_json::nlohmann_json)
target_sources(test_e2e PRIVATE ${PROJECT_SOURCE_DIR}/tests/daemon/control/support/socket_client.cpp)
add_dependencies(test_e2e laminad laminactl lamina)
