# core/: all computation, no I/O, no threads. Each subfolder is one static
# library (lamina_core_<folder>); lamina_core bundles them all.
add_library(lamina_core_base INTERFACE)   # geometry/, error.hpp: header-only value types
target_include_directories(lamina_core_base INTERFACE ${PROJECT_SOURCE_DIR})

file(GLOB children LIST_DIRECTORIES true "${CMAKE_CURRENT_SOURCE_DIR}/*")
list(SORT children)
foreach(child IN LISTS children)
  if(IS_DIRECTORY "${child}" AND EXISTS "${child}/CMakeLists.txt")
    add_subdirectory("${child}")
  endif()
endforeach()

add_library(lamina_core INTERFACE)
foreach(part nurbs model slice toolpath gcode import mesh)
  if(TARGET lamina_core_${part})
    target_link_libraries(lamina_core INTERFACE lamina_core_${part})
  endif()
endforeach()
target_link_libraries(lamina_core INTERFACE lamina_core_base)
