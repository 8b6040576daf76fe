// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
// froth — one hot function compiled twice, and the copy chosen at load time.
//
// The sweep and the force loops are floating-point bound; with FMA and AVX2
// (x86-64-v3, every x86 server CPU since about 2015) the same source runs
// faster (measured in doc/speed-vs-error.md).  Building the whole project with
// -march=native would do the same but ties the binaries to the build host
// (a cluster's login node is not always its compute nodes) and mixes Eigen
// ABIs with the function object, which OpenFOAM compiles for the baseline.
// GCC's target_clones compiles the marked function for both and picks one
// through an ifunc when the library loads; elsewhere, and in a build with
// FROTH_PORTABLE (./Allwmake --portable), the macro is empty.
#pragma once

#if !defined(FROTH_PORTABLE) && defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && __GNUC__ >= 12 && defined(__ELF__)
#define FROTH_CPU_CLONES __attribute__((target_clones("arch=x86-64-v3", "default")))
#else
#define FROTH_CPU_CLONES
#endif
