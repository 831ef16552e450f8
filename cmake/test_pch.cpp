// The one source of lamina_test_pch (cmake/LaminaTargets.cmake): a library
// that exists only to build the precompiled header every test suite reuses.
namespace lamina::test_pch {
int anchor() { return 0; }
}  // namespace lamina::test_pch
