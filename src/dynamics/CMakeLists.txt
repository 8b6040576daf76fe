# frothDynamics: the OpenFOAM-free foam dynamics (method.md §1, §4–§7) on top
# of the geometry core.
add_library(frothDynamics STATIC
  src/AnalyticFields.cpp
  src/Bubbles.cpp
  src/Bursting.cpp
  src/Classification.cpp
  src/BubbleFoam.cpp
  src/BubbleFoamLone.cpp
  src/BubbleFoamMultirate.cpp
  src/Substep.cpp
  src/InducedFlow.cpp
  src/LoneBubbles.cpp
  src/LinearSystem.cpp
  src/SymmetricBlockMatrix.cpp
  src/Parameters.cpp
  src/OverlapGeometry.cpp
  src/PowerDiagramGeometry.cpp
  src/StepLimits.cpp
  src/Topology.cpp
  src/VolumeCorrection.cpp
  src/forces/Buoyancy.cpp
  src/forces/Damping.cpp
  src/forces/Drag.cpp
  src/forces/DragLaws.cpp
  src/forces/ForceModels.cpp
  src/forces/ForceTable.cpp
  src/forces/Gravity.cpp
  src/forces/LiquidAdhesion.cpp
  src/forces/Pinning.cpp
  src/forces/SolidAdhesion.cpp
  src/forces/SolidAttraction.cpp
  src/forces/StrongInteraction.cpp
  src/forces/WeakInteraction.cpp
)
target_include_directories(frothDynamics PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(frothDynamics PUBLIC frothCore Eigen3::Eigen PRIVATE CGAL::CGAL)
# Position-independent (it is linked into libfroth.so), but nobody interposes
# its symbols: without this, -fPIC keeps GCC from inlining CGAL's out-of-class
# template functions, and the triangulation runs slower than CGAL's own build
# (the floor of doc/speed-vs-error.md).
target_compile_options(frothDynamics PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra>
                       $<$<CXX_COMPILER_ID:GNU>:-fno-semantic-interposition>)
