# laminactl: the client of laminad's control socket (uses base64 from control/).
lamina_add_executable(laminactl DEPS lamina_daemon_common lamina_daemon_control nlohmann_json::nlohmann_json)
