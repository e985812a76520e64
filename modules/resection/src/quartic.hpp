// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// Positive real roots of a quartic, robust to a vanishing leading coefficient, to clustered and
// to double roots.
#ifndef OPENCV_RESECTION_QUARTIC_HPP
#define OPENCV_RESECTION_QUARTIC_HPP

namespace cv {
namespace resection {
namespace core {

/** Positive real roots of c[0] x^4 + c[1] x^3 + c[2] x^2 + c[3] x + c[4] = 0, ascending.
 *
 *  The paper's appendix (eqs. A1-A14) solves eq. 27 by Ferrari's formulas; in double precision
 *  those lose real roots where roots cluster (a pair 1.5e-4 apart came out as one) and at double
 *  roots (1 +- 6.7e-8 i). Here the real roots are isolated instead: between consecutive real
 *  roots of the derivative the polynomial is monotone, so each such interval holds at most one
 *  root, found by Newton steps safeguarded by bisection; the derivative's roots come the same way
 *  from the second derivative (a quadratic). A local extremum whose value vanishes to rounding
 *  counts as a (double) root. The variable is inverted (x -> 1/x) when |c[0]| < |c[4]|, so a
 *  vanishing leading coefficient (N1 -> 0, a root running to infinity) never divides.
 *  Callers must verify the roots (a near-double root can be a complex pair with a tiny imaginary
 *  part).
 *  @return the number of roots written to roots (0 to 4). */
int positiveQuarticRoots(const double c[5], double roots[4]);

/** Positive near-roots of the same quartic, ascending: where a pair of real roots has become a
 *  complex pair (with noisy data, the two roots of eq. 21 near a double root). Two kinds:
 *  the local minima of |f| that do not reach zero, i.e. critical points (roots of the derivative,
 *  isolated as in positiveQuarticRoots()) whose neighbouring critical points (or the ends 0 and
 *  Cauchy's bound) carry values of the same sign and larger magnitude, the value exceeding the
 *  double-root tolerance of positiveQuarticRoots() (so a root it reports is never a near-root);
 *  and the real parts of the complex pairs of Ferrari's factorisation (appendix, eqs. A2-A14),
 *  for a pair next to a real root that leaves no extremum of its own. A real part within 1e-6 of
 *  an extremum is not repeated. Same variable (x or 1/x) as positiveQuarticRoots(). A caller
 *  decides how near is near enough (the P3P kernel by the misfit of the resulting pose).
 *  @return the number of near-roots written (0 to 4). */
int positiveQuarticNearRoots(const double c[5], double nearRoots[4]);

}  // namespace core
}  // namespace resection
}  // namespace cv

#endif
