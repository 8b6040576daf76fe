# Unit and verification tests of the foam core.  Each GoogleTest case is a
# ctest test of its own (Suite.Name), run in its own process.  Full-size
# variants run when FROTH_TEST_FULL=1 is set in the environment.
include(GoogleTest)

function(froth_core_test name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE frothCore GTest::gtest_main ${ARGN})
  gtest_discover_tests(${name})
endfunction()

froth_core_test(testBallGeometry)
froth_core_test(testPowerDiagram)
froth_core_test(testRandomFoam CGAL::CGAL)
froth_core_test(testPowerDiagramUpdate)
froth_core_test(testPowerDiagramNearCoincident)
froth_core_test(testPowerDiagramFlatCells)
froth_core_test(testFoamSurface)
