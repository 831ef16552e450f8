# daemon/: the programs. common/ is shared edge code (arguments, files,
# logging); cli/ is `lamina`, laminad/ the service, laminactl/ its client.
file(GLOB children LIST_DIRECTORIES true "${CMAKE_CURRENT_SOURCE_DIR}/*")
list(SORT children)
foreach(child IN LISTS children)
  if(IS_DIRECTORY "${child}" AND EXISTS "${child}/CMakeLists.txt")
    add_subdirectory("${child}")
  endif()
endforeach()
