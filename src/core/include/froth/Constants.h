// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
// froth — the one definition of the mathematical constants the core, the
// dynamics and the applications share.
#pragma once

namespace froth {

constexpr double pi = 3.14159265358979323846;

} // namespace froth
