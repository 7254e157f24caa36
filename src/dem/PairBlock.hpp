// The Hertz-Mindlin forces of a block of touching particle pairs, a lane per
// pair (doc/physics.md 1.2, the law of ContactLaws.hpp's contactForce written
// without branches). The engine gathers the pairs' positions, velocities and
// histories into the block, the kernel computes every lane with the same
// instructions, so the compiler can take two to eight pairs per instruction,
// and the engine scatters the forces back in list order.
#pragma once

#include <cstddef>
#include <cstdint>

namespace dem {

struct PairBlock
{
    static constexpr std::size_t size = 128;

    // the pair: particle i, its neighbour-list entry k and the neighbour j
    // (filled and read by the engine, not by the kernel)
    std::int32_t i[size], k[size], j[size];
    std::uint8_t scalar[size];   //!< the pair's law is not the kernel's: its lane is not used
    // the running sum of particle owner's own share of its pairs' force and
    // torque, added to it when its pairs are done (the engine's, across blocks)
    std::int32_t owner = -1;
    double ownF[3] = {0, 0, 0}, ownT[3] = {0, 0, 0};

    // in: d = x_i - x_j, the radii, 1/m_i + 1/m_j, v_i - v_j, the spins, the
    // tangential displacement and the pair's coefficients
    double dx[size], dy[size], dz[size];
    double ri[size], rj[size], imSum[size];
    double vx[size], vy[size], vz[size];
    double wix[size], wiy[size], wiz[size];
    double wjx[size], wjy[size], wjz[size];
    double hx[size], hy[size], hz[size];      // in and out
    double twoEstar[size], stOverSn[size], dampN[size], dampT[size], mu[size];

    // out: the force on i, the torques on i and j, the overlap
    double fx[size], fy[size], fz[size];
    double tix[size], tiy[size], tiz[size];
    double tjx[size], tjy[size], tjz[size];
    double delta[size];
    double again[size];   //!< 1: the lane is computed again in full (the kernel's own)
};

//- Whether a lane of [0, n) overlaps by more than maxOverlapRatio times the
//  smaller radius, or has coincident centres (after hertzMindlinBlock). One
//  test over the block; the engine looks at the lanes in order only when it
//  fails.
bool overlapBeyond(const PairBlock& b, std::size_t n, double maxOverlapRatio);

//- Fill the outputs of lanes [0, n) of b. The history advances by
//  dtHistory*v_t (0: forces of the step's own velocities, history kept).
void hertzMindlinBlock(PairBlock& b, std::size_t n, double dtHistory);

} // namespace dem
