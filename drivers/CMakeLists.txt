# drivers/: byte transports, USB discovery, the printer line protocol and the
# mock printer. Each subfolder is one static library (lamina_drivers_<folder>);
# lamina_drivers bundles them.
file(GLOB children LIST_DIRECTORIES true "${CMAKE_CURRENT_SOURCE_DIR}/*")
list(SORT children)
foreach(child IN LISTS children)
  if(IS_DIRECTORY "${child}" AND EXISTS "${child}/CMakeLists.txt")
    add_subdirectory("${child}")
  endif()
endforeach()
add_library(lamina_drivers INTERFACE)
foreach(part link transport usb mock)
  if(TARGET lamina_drivers_${part})
    target_link_libraries(lamina_drivers INTERFACE lamina_drivers_${part})
  endif()
endforeach()
