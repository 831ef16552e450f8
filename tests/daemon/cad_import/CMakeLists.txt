if(TARGET lamina_cad_import)
  find_package(OpenCASCADE REQUIRED)
  lamina_add_test_suite(test_daemon_cad_import LABEL daemon DEPS lamina_cad_import lamina_daemon_common lamina_core_slice)
  target_include_directories(test_daemon_cad_import SYSTEM PRIVATE ${OpenCASCADE_INCLUDE_DIR})
  target_link_libraries(test_daemon_cad_import PRIVATE TKSTEP TKIGES TKXSBase TKPrim TKBO TKShHealing
    TKTopAlgo TKGeomAlgo TKBRep TKGeomBase TKG3d TKG2d TKMath TKernel PkgConfig::POLYCLIPPING)
endif()
