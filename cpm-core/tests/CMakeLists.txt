find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(cpm_core_tests
  test_grid.cpp
  test_statistics.cpp
  test_stress.cpp
  test_collision.cpp
  test_dissipation.cpp
  test_drag.cpp
  test_walls.cpp
  test_surface_walls.cpp
  test_wall_models.cpp
  test_packing.cpp
  test_integrator.cpp
  test_stepper.cpp
  test_stepper_physics.cpp
  test_halo.cpp
  test_poly_mesh.cpp
  test_poly_operators.cpp
  test_poly_stencil.cpp
  test_poly_statistics.cpp
  test_poly_stepper.cpp
  test_openfoam_mesh.cpp)
target_link_libraries(cpm_core_tests PRIVATE cpm::core GTest::gtest GTest::gtest_main)
gtest_discover_tests(cpm_core_tests PROPERTIES LABELS unit)
