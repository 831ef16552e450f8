# `lamina`: one executable from every command_*.cpp here (each registers itself).
set(lamina_cli_deps lamina_daemon_common lamina_core)
foreach(optional lamina_drivers lamina_import_occt)
  if(TARGET ${optional})
    list(APPEND lamina_cli_deps ${optional})
  endif()
endforeach()
lamina_add_executable(lamina DEPS ${lamina_cli_deps})
