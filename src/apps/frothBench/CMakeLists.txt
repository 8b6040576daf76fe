add_executable(frothBench frothBench.cpp SceneBenchmark.cpp)
target_link_libraries(frothBench PRIVATE frothCore CGAL::CGAL)
# --phase step lives in the dynamics library (froth::runStepBenchmark).
if(TARGET frothDynamics)
  target_link_libraries(frothBench PRIVATE frothDynamics)
  target_compile_definitions(frothBench PRIVATE FROTH_HAVE_DYNAMICS)
endif()
