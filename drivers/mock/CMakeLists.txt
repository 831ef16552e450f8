# The mock printer: a Marlin emulator on a pty with fault injection.
lamina_add_library(lamina_drivers_mock DEPS lamina_drivers_transport lamina_asio nlohmann_json::nlohmann_json)
