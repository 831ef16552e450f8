lamina_add_library(lamina_daemon_config DEPS nlohmann_json::nlohmann_json lamina_daemon_common)
target_compile_definitions(lamina_daemon_config PRIVATE
  LAMINA_INSTALLED_CONFIG="${CMAKE_INSTALL_FULL_SYSCONFDIR}/lamina/lamina.json"
  LAMINA_SOURCE_CONFIG="${PROJECT_SOURCE_DIR}/config/lamina.json")
