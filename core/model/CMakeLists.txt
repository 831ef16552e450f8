# core/model: the Model → Body → Face value types, the `lamina-nurbs` JSON
# reader and writer, the example models built from the NURBS builders, and
# model-level checks (bounds, warnings). Pure computation, no I/O.
lamina_add_library(lamina_core_model DEPS lamina_core_nurbs nlohmann_json::nlohmann_json)
