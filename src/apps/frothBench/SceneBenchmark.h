// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
// frothBench --scene: the paper's three timing scenes (§7), foam only, in a
// still liquid with a flat surface, one BubbleFoam::advance(1/30 s) per frame.
#pragma once

namespace froth {

/// Runs `frothBench --scene NAME [options]`; returns the exit status.
int runSceneBenchmark(int argc, char** argv);

} // namespace froth
