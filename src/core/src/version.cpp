// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
#include <froth/version.h>

namespace froth {

const char* versionString() { return "0.1.0"; }

} // namespace froth
