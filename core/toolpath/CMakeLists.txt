# core/toolpath: one Layer (plus its neighbours for skins) → ordered extrusion paths.
lamina_add_library(lamina_core_toolpath DEPS lamina_core_base PkgConfig::POLYCLIPPING)
