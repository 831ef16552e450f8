lamina_add_library(lamina_daemon_job DEPS lamina_asio nlohmann_json::nlohmann_json lamina_daemon_common
                   lamina_core_slice lamina_core_gcode)
