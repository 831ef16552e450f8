# The STEP/IGES importer, built on OpenCASCADE. Optional: without OpenCASCADE
# the model loader says "STEP support not built".
if(NOT LAMINA_WITH_OCCT)
  return()
endif()
find_package(OpenCASCADE QUIET)
if(NOT OpenCASCADE_FOUND)
  message(STATUS "OpenCASCADE not found: STEP/IGES import is not built")
  return()
endif()
lamina_add_library(lamina_cad_import DEPS lamina_core_base lamina_core_nurbs)
target_include_directories(lamina_cad_import SYSTEM PRIVATE ${OpenCASCADE_INCLUDE_DIR})
target_link_libraries(lamina_cad_import PRIVATE
  TKSTEP TKSTEPBase TKIGES TKXSBase TKShHealing TKTopAlgo TKGeomAlgo TKBRep TKGeomBase TKG3d TKG2d
  TKMath TKernel)
target_compile_definitions(lamina_cad_import PUBLIC LAMINA_HAVE_CAD_IMPORT=1)
target_link_libraries(lamina_cad_import PUBLIC lamina_core_import)
