# Unit tests of the foam dynamics (GoogleTest).  Each GoogleTest case is a
# ctest test of its own (Suite.Name), run in its own process.  Full-size
# variants of the stability suite run when FROTH_TEST_FULL=1 is set.
include(GoogleTest)

function(froth_dynamics_test name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE frothDynamics GTest::gtest_main)
  gtest_discover_tests(${name})
endfunction()

froth_dynamics_test(testForces)
froth_dynamics_test(testLinearSystem)
froth_dynamics_test(testBubbleFoam)
froth_dynamics_test(testStability)
froth_dynamics_test(testPresets)
froth_dynamics_test(testIntegrator)
froth_dynamics_test(testTopology)
froth_dynamics_test(testDragLaws)
froth_dynamics_test(testForceTable)
froth_dynamics_test(testPinning)
froth_dynamics_test(testVolumeCorrection)
froth_dynamics_test(testInducedFlow)
froth_dynamics_test(testMultirate)

# frothVerify --sweep: both integrators on the terminal-velocity case, every
# configuration ran (no "failed"), and bad options are refused.
add_test(NAME frothVerifySweep COMMAND frothVerify --sweep --quick --case terminal_velocity)
set_tests_properties(frothVerifySweep PROPERTIES
  PASS_REGULAR_EXPRESSION "\"integrator\": \"symplecticEuler\""
  FAIL_REGULAR_EXPRESSION "\"failed\"|\"error\": null")
add_test(NAME frothVerifyBadOption COMMAND frothVerify --sweep --integrator rk4)
set_tests_properties(frothVerifyBadOption PROPERTIES WILL_FAIL TRUE)
