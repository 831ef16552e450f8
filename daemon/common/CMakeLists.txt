lamina_add_library(lamina_daemon_common DEPS lamina_core_base lamina_core_model lamina_core_import)
if(TARGET lamina_cad_import)
  target_link_libraries(lamina_daemon_common PUBLIC lamina_cad_import)
endif()
