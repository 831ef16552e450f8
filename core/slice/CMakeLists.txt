# core/slice: the point-based slicer (patch index, sampling, named cells,
# contours, touches, regions) and the layer output writers. Pure computation.
lamina_add_library(lamina_core_slice DEPS lamina_core_nurbs lamina_core_base PkgConfig::POLYCLIPPING)
