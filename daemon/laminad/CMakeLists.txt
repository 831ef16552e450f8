# laminad: the service. The composition root (main.cpp) wires the control
# socket, the job manager and the printer service on one event loop.
set(laminad_deps lamina_daemon_control lamina_daemon_job lamina_daemon_config lamina_daemon_common
    lamina_drivers lamina_core)
lamina_add_executable(laminad DEPS ${laminad_deps})
target_compile_definitions(laminad PRIVATE
  LAMINA_VERSION="${PROJECT_VERSION}")
