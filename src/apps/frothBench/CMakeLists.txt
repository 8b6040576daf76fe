# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright froth authors
# frothBench: the geometry, step, surface, scene and soak benchmarks (frothBench --help).
add_executable(frothBench frothBench.cpp SceneBenchmark.cpp SoakBenchmark.cpp StepBenchmark.cpp SurfaceBenchmark.cpp)
target_link_libraries(frothBench PRIVATE frothCore frothDynamics frothScenes CGAL::CGAL)
