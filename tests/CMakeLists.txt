# Unit and verification tests of the foam core (GoogleTest, run by ctest from ./Alltest).
add_subdirectory(core)
add_subdirectory(dynamics)
