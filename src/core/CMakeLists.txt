# frothCore: the OpenFOAM-free foam geometry (power diagram, contacts, volumes,
# films, the foam as a surface mesh, a spatial order of the bubbles).
# CGAL stays private: the public headers need Eigen only.
add_library(frothCore STATIC
  src/FoamSurface.cpp
  src/FlipRepair.cpp
  src/PowerDiagram.cpp
  src/PowerDiagramFilms.cpp
  src/PowerDiagramSweeps.cpp
  src/SpatialOrder.cpp
  src/version.cpp
)
target_include_directories(frothCore PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
find_package(Threads REQUIRED)
target_link_libraries(frothCore PUBLIC Eigen3::Eigen Threads::Threads PRIVATE CGAL::CGAL)
# Position-independent (it is linked into libfroth.so), but nobody interposes
# its symbols: without this, -fPIC keeps GCC from inlining CGAL's out-of-class
# template functions, and the triangulation runs slower than CGAL's own build
# (the floor of doc/speed-vs-error.md).
target_compile_options(frothCore PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra>
                       $<$<CXX_COMPILER_ID:GNU>:-fno-semantic-interposition>)
