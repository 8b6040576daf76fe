# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright froth authors
# The paper's scenes, shared by frothBench (--scene) and frothVerify.
add_library(frothScenes STATIC PaperScenes.cpp)
target_include_directories(frothScenes PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(frothScenes PUBLIC frothDynamics)
