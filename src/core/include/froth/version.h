// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
// froth core version.
#ifndef FROTH_VERSION_H
#define FROTH_VERSION_H

namespace froth {

/// "major.minor.patch" of the foam core library.
const char* versionString();

} // namespace froth

#endif
