add_executable(frothBench frothBench.cpp)
target_link_libraries(frothBench PRIVATE frothCore CGAL::CGAL)
