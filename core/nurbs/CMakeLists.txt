# core/nurbs: the NURBS kernel (knot vectors, basis functions, evaluation,
# knot insertion, Bezier decomposition and subdivision, bounds, exact
# rational builders and rigid transforms). Pure computation, no I/O.
lamina_add_library(lamina_core_nurbs DEPS lamina_core_base)
