# core/gcode: profiles, settings, and the Marlin G-code writer fed layer by layer.
lamina_add_library(lamina_core_gcode DEPS lamina_core_toolpath nlohmann_json::nlohmann_json)
