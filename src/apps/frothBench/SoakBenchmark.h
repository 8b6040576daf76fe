// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
// frothBench --soak: a long run with injection, bursting and removal that
// checks the bookkeeping and finiteness after every advance and the growth
// of the resident memory after the warm-up.
#pragma once

namespace froth {

/// Runs `frothBench --soak [options]`; returns the exit status.
int runSoakBenchmark(int argc, char** argv);

} // namespace froth
