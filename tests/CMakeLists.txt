# tests/ mirrors the source folders: tests/core/nurbs tests core/nurbs, and so
# on. Every folder with a CMakeLists.txt declares one GoogleTest executable.
lamina_add_children(${CMAKE_CURRENT_SOURCE_DIR}/core)
if(NOT LAMINA_CORE_ONLY)
  foreach(part drivers daemon e2e fuzz)
    lamina_add_children(${CMAKE_CURRENT_SOURCE_DIR}/${part})
  endforeach()
endif()
