# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright froth authors
# frothFuzz: the geometry core on random and adversarial sets (frothFuzz --help).
add_executable(frothFuzz frothFuzz.cpp)
target_link_libraries(frothFuzz PRIVATE frothCore CGAL::CGAL)
