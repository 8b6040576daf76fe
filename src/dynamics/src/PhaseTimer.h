// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
// Adds the wall-clock time of a scope to one of the PhaseTimes (private to
// the dynamics library).
#pragma once

#include <chrono>

namespace froth {

class PhaseTimer
{
public:
    explicit PhaseTimer(double& slot) : slot_(slot), t0_(Clock::now()) {}
    ~PhaseTimer() { slot_ += std::chrono::duration<double>(Clock::now() - t0_).count(); }
    PhaseTimer(const PhaseTimer&) = delete;
    PhaseTimer& operator=(const PhaseTimer&) = delete;

private:
    typedef std::chrono::steady_clock Clock;
    double& slot_;
    Clock::time_point t0_;
};

} // namespace froth
