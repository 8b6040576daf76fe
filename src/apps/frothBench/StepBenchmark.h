// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
// frothBench — the step benchmark behind `frothBench --phase step`.
//
//   frothBench --phase step --bubbles N [--repeat R] [--seed S] [--warmup W]
//              [--preconditioner jacobi|blockJacobi|incompleteCholesky]
//              [--passes P] [--measure 0|1] [--h SECONDS]
//              [--tolerance PCG_RELATIVE_RESIDUAL (1e-4)] [--max-displacement RADII (0.5)]
//              [--frame]
//
// A dense foam (froth::makeRandomFoam(N, S), radii 0.1-1.2 mm) at rest in
// an open box half filled with still liquid, under gravity, with every
// default force, volume correction and bursting: R full steps
// (BubbleFoam::advance(h): geometry, classification, forces, solve, walls, volume
// correction, topology changes) after W untimed ones, and R bare CGAL
// Regular_triangulation_3 builds of the same weighted points (floor).
// Prints one JSON object per step, then a summary whose last line has
// bubbles, floor_s, step_s (median time of one step of the algorithm: an
// advance(h) that sub-stepped counts as that many steps), ratio, per-phase
// medians, pcg_iterations, advance_s (median time of advance(h)) and
// peak_bytes_per_bubble (peak RSS over the generated input, from building
// the foam through the timed steps, / N).  --frame sets h = 1/30 s: advance_s
// is then the time of one 30 Hz frame (its sub-steps at maxStep 0.02 s).
#pragma once

namespace froth {

/// argv as frothBench received it (options after the program name); returns
/// the exit status.
int runStepBenchmark(int argc, char** argv);

} // namespace froth
