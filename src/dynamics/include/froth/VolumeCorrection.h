// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
// froth dynamics — volume correction (method.md §6):
//     r_i <- r_i (1 + gamma h ((V0_i / V_i)^(1/3) - 1)),
// gamma h clamped to 1 and the ratio clamped so that a hidden bubble
// (V_i = 0) grows by a bounded factor instead of blowing up.
#pragma once

#include <vector>

#include "froth/Topology.h"

namespace froth {

struct VolumeError
{
    Scalar max = 0, mean = 0;
};

/// Relative error |f_i V_i - V0_i| / V0_i, f_i the solid factor per bubble.
VolumeError volumeError(const Bubbles& b, const Topology& t, const std::vector<Scalar>& factor);
VolumeError volumeError(const Bubbles& b, const std::vector<Scalar>& volumes, const std::vector<Scalar>& factor);

/// The volumes of t (measured with the bubbles at x0 and the current radii)
/// carried to the current centres to first order: a film of area A_ij whose
/// plane, at a_ij = (d^2 + w_i - w_j) / (2 d) from x_i, moves with the
/// centre distance d gives V_i += A_ij (da_ij/dd) delta d (the tilt of the
/// plane is left out: second order for a film centred on the axis).  Needs
/// t.hasFilms; without films the measured volumes.
std::vector<Scalar> movedVolumes(const Bubbles& b, const Topology& t, const std::vector<Vec3>& x0);

/// One correction pass on the radii from the volumes V_i: the paper's
/// per-bubble relaxation above.
void correctVolumes(Bubbles& b, const std::vector<Scalar>& volumes, const std::vector<Scalar>& factor, Scalar gammaH);

/// One Newton step on the power weights w_i = r_i^2 (method.md §6, "Volume
/// correction as a solve") from the volumes V_i, with the Jacobian of the
/// geometry t (films, hidden bubbles) measured with the centres at x:
///     J dw = gamma h (V0_i / f_i - V_i),
///     J_ij = -A_ij / (2 d_ij),  J_ii = sum_j A_ij / (2 d_ij) + S_i / (2 r_i),
/// A_ij the film areas, S_i the free sphere area of bubble i (from the
/// divergence theorem, 3 V_i = r_i S_i + sum_j a_ij A_ij, a_ij the distance
/// of the power plane).  J is a graph Laplacian plus a positive diagonal:
/// SPD, solved by CG.  A bubble grows only by the volume its neighbours give
/// up or its free surface can take, so a squeezed bubble is not inflated
/// past what its cell can hold.  Hidden bubbles (no cell) grow by the
/// per-pass bound until they show.
///
/// damping (Marquardt) scales J's diagonal, and the right-hand side with
/// it, by 1 + damping: a bubble on its own is corrected as before, the
/// coupled modes less, the nearly singular ones (weights raised together
/// across a closed cluster move only its rim) much less.  Undamped, those
/// modes ask for weight changes that grow with the square of the cluster's
/// width; where the volumes also follow the weights far from linearly (a
/// ball about to fill its cell, centres moved a long step since they were
/// measured), the per-pass bound clips them, and a clipped bubble and its
/// neighbours swing from one bound to the other at every pass.  Returns
/// the CG iterations.
int correctVolumesNewton(Bubbles& b, const Topology& t, const std::vector<Vec3>& x, const std::vector<Scalar>& volumes,
                         const std::vector<Scalar>& factor, Scalar gammaH, Scalar damping = 0);

/// The Jacobian of the cell volumes in the power weights w_i = r_i^2 above,
/// of the geometry t measured with the centres at x and the radii r: the
/// off-diagonal -c_e per contact e (c_e = A_e / (2 d_e), 0 without a film)
/// and the diagonal.
struct VolumeJacobian
{
    std::vector<Scalar> edge, diag;
};
VolumeJacobian volumeJacobian(const std::vector<Scalar>& r, const Topology& t, const std::vector<Vec3>& x);
/// The Newton pass above with its Jacobian given (measured with b's radii).
int correctVolumesNewton(Bubbles& b, const Topology& t, const VolumeJacobian& jacobian,
                         const std::vector<Scalar>& volumes, const std::vector<Scalar>& factor, Scalar gammaH,
                         Scalar damping = 0);

/// The volumes of t carried, to first order, across a change of the radii
/// from rBefore (those t was measured with, at the current centres) to b's:
/// V += J (w - wBefore), J = volumeJacobian(rBefore, t, b.x).  The last
/// correction pass's geometry then serves the next step, which would measure
/// the same foam with the corrected radii.
void carryVolumes(const Bubbles& b, const std::vector<Scalar>& rBefore, const VolumeJacobian& J, Topology& t);

/// Bound on the per-pass cube-root ratio (a radius changes by at most 25 %
/// per pass).
constexpr Scalar maxVolumeRatioRoot = 1.25;
/// Bound on a radius, in volume-equivalent radii (a dry close-packed foam
/// needs ~1.8).
constexpr Scalar maxRadiusFactor = 2.5;

} // namespace froth
