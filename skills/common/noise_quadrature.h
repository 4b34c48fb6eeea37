// Fixed quadratures over the noise of one simulator cycle (PHYSICS.md 4.3, 5.6), for moves that
// price noise risk in their model successors (METHODS.md 1.1: the model is noise-free, the real
// step is not). Both noise sources are uniform in a disc (rcssserver's polar noise): kick noise of
// radius max_rand on the kick acceleration, motion noise of radius rand * |v| on a velocity.
//
// - PolarGrid: `radii` x 16 midpoint points of a disc (radius fraction (i + 0.5) / radii, angle
//   2 pi (j + 0.5) / 16), for one noise source (the kick's success probability).
// - NoisePairPoints: 64 points of two independent discs (a kick-noise offset and a motion-noise
//   offset, each as radius fraction x unit direction) from a 4-D Kronecker sequence (generalised
//   golden ratio), so every action is judged against the same noise sample.
// Tables are built once from divisions, cos and sin only: identical on every IEEE machine.
#pragma once

namespace stormer::skills {

/// Angles of the polar midpoint grid.
inline constexpr int kQuadratureAngles = 16;

/// cos and sin of the quadrature angles 2 pi (j + 0.5) / kQuadratureAngles.
struct QuadratureAngles {
  double c[kQuadratureAngles];
  double s[kQuadratureAngles];
};
const QuadratureAngles& PolarQuadratureAngles();

/// Points of NoisePairPoints.
inline constexpr int kNoisePairPoints = 64;

/// Offsets within the unit disc: (kx, ky) for the first noise source (e.g. the kick's), (mx, my)
/// for the second (e.g. the ball's motion noise); scale each by its radius.
struct NoisePairTable {
  double kx[kNoisePairPoints], ky[kNoisePairPoints];
  double mx[kNoisePairPoints], my[kNoisePairPoints];
};
const NoisePairTable& NoisePairPoints();

/// The number of the 64 points of NoisePairPoints for which
///   x = c.x + a * kx + b * mx,  y = c.y + a * ky + b * my  (in this order of operations)
/// lies outside the ring lo <= |(x, y)| <= hi, i.e. x^2 + y^2 < lo^2 or > hi^2: a ball at c
/// displaced by noise of radii a and b leaves a ring. Vectorised over the points (AVX-512,
/// AVX2 or the baseline, chosen at run time; the same bits in every case).
int NoisePairPointsOutsideRing(double cx, double cy, double a, double b, double lo, double hi);

}  // namespace stormer::skills
