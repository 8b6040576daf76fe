// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
// frothBench --phase surface — the cost of one frame of foam surface output.
//
//   frothBench --phase surface --bubbles N [--level L] [--repeat R] [--seed S] [--out FILE.ply]
//
// On froth::makeRandomFoam(N, S) (RandomFoam.h), per repetition, in CPU
// seconds of the process:
//   diagram_s   PowerDiagram::build + computeContacts (the writer builds its own)
//   surface_s   froth::foamSurface at icosphere level L (default 2)
//   ply_s       froth::writePly to FILE (default frothBench-surface.ply, removed after)
// then a summary of medians with total_s, faces, points and ply_bytes.
#pragma once

namespace froth {

/// argv as frothBench received it; returns the exit status.
int runSurfaceBenchmark(int argc, char** argv);

} // namespace froth
