// hertzMindlinBlock: ContactLaws.hpp's contactForce for the Hertz-Mindlin law,
// lane by lane, every branch of it a selection between two computed values
// (a lane computes both sides). The side not taken is computed from arguments
// that are harmless where they can be (no 0/0, x/0 or square root of a negative
// number in the source), but the compiler may still evaluate a division of a
// lane whose result is dropped; a run that traps floating-point exceptions
// (OpenFOAM's FOAM_SIGFPE) has them masked for the kernel, and the status
// flags it raised discarded, so that only the engine's own checks (a NaN
// position, a runaway overlap) judge its results.
// The kernel is compiled for AVX-512, AVX2 and the baseline, and the loader
// picks the widest the processor has. Floating-point contraction is off for
// this file, so every version gives the same bits.
#include "dem/PairBlock.hpp"

#include <cmath>
#include <cstdint>
#if defined(__x86_64__) || defined(__SSE__)
#include <xmmintrin.h>
#else
#include <cfenv>
#endif

namespace dem {

namespace {

// One lane of the law. Full: every branch. Not full: the branches of a lasting
// contact that does not slide only, without the square roots and divisions of
// the damping weight of a contact's first and last step and of the Coulomb
// limit (seven of the lane's sixteen); a lane in its first or last step or
// sliding is flagged, keeps its history and is computed again in full. Where
// neither is the case both give the same bits.
template<bool Full>
inline __attribute__((always_inline))
void lane(PairBlock& b, std::size_t q, double h, double dtHistory)
{
    const double dx = b.dx[q], dy = b.dy[q], dz = b.dz[q];
    const double ri = b.ri[q], rj = b.rj[q], imSum = b.imSum[q];
    const double sumR = ri + rj;
    const double dist2 = dx*dx + dy*dy + dz*dz;
    // 1/dist, R* = ri rj/sumR and m* = 1/(1/mi + 1/mj) from one division
    const double inv = 1.0/(dist2*sumR*imSum);
    const double dist = std::sqrt(dist2);
    const double delta = sumR - dist;
    const double s = dist*inv*sumR*imSum;
    const double nx = dx*s, ny = dy*s, nz = dz*s;
    const double rStar = ri*rj*(inv*dist2*imSum);
    const double mStar = inv*dist2*sumR;
    const double ai = ri - 0.5*delta, aj = rj - 0.5*delta;

    // contact-point velocity of i relative to j: v_i - v_j - (a_i w_i + a_j w_j) x n
    const double cx = ai*b.wix[q] + aj*b.wjx[q];
    const double cy = ai*b.wiy[q] + aj*b.wjy[q];
    const double cz = ai*b.wiz[q] + aj*b.wjz[q];
    const double ux = b.vx[q] - (cy*nz - cz*ny);
    const double uy = b.vy[q] - (cz*nx - cx*nz);
    const double uz = b.vz[q] - (cx*ny - cy*nx);
    const double vn = ux*nx + uy*ny + uz*nz;
    const double vtx = ux - vn*nx, vty = uy - vn*ny, vtz = uz - vn*nz;

    // S_n = 2 E* sqrt(R* delta); F_n = 2/3 S_n delta; damping as contactForce
    const double sn = b.twoEstar[q]*std::sqrt(rStar*delta);
    const double fnElastic = (2.0/3.0)*sn*delta;
    const double root = std::sqrt(sn*mStar);
    double etaN = b.dampN[q]*root;
    const double st = b.stOverSn[q]*sn;
    const double etaT = b.dampT[q]*root;
    // the first and the last step of a contact: the damping of its time on
    const double reach = std::abs(vn)*h;
    const double edgeLimit = vn < 0 ? 2*reach : reach;
    const bool edge = delta < edgeLimit;
    if (Full)
    {
        const double r = delta/(edge ? reach : delta);   // edge: reach > delta/2 > 0
        const double weight = 0.4*(1 + r)*std::sqrt(std::sqrt((1 + r)/r));
        etaN = edge ? etaN*weight : etaN;
    }
    const double hm = h/mStar;
    const double vnNow = (vn + hm*fnElastic)/(1 + hm*etaN);
    double fn = fnElastic - etaN*vnNow;
    fn = fn < 0 ? 0.0 : fn;

    // tangential displacement rotated into the tangent plane (its length
    // kept), advanced by v_t dt; spring + dashpot with the Coulomb limit
    double hx = b.hx[q], hy = b.hy[q], hz = b.hz[q];
    const double sh = hx*nx + hy*ny + hz*nz;
    const double x2 = hx*hx + hy*hy + hz*hz;
    const bool tilt = sh != 0;
    const double qq = sh*sh/(tilt ? x2 : 1.0);        // tilt: x2 > 0
    const double series = 1 + qq*(0.5 + 0.375*qq);
    const double exact = 1/std::sqrt(qq < 1 ? 1 - qq : 1.0);
    double factor = qq < 1 ? exact : 1.0;
    factor = qq < 1e-4 ? series : factor;
    hx = tilt ? (hx - sh*nx)*factor : hx;
    hy = tilt ? (hy - sh*ny)*factor : hy;
    hz = tilt ? (hz - sh*nz)*factor : hz;
    hx += dtHistory*vtx;
    hy += dtHistory*vty;
    hz += dtHistory*vtz;
    double ftx = -st*hx - etaT*vtx;
    double fty = -st*hy - etaT*vty;
    double ftz = -st*hz - etaT*vtz;
    const double limit = b.mu[q]*fn;
    const double ft2 = ftx*ftx + fty*fty + ftz*ftz;
    const bool slide = ft2 > limit*limit;
    if (Full)
    {
        const double scale = limit/std::sqrt(slide ? ft2 : 1.0);   // slide: ft2 > 0
        ftx = slide ? ftx*scale : ftx;
        fty = slide ? fty*scale : fty;
        ftz = slide ? ftz*scale : ftz;
        const double back = -1.0/(slide ? st : 1.0);   // slide: st > 0 (a loaded contact)
        b.hx[q] = slide ? back*ftx : hx;
        b.hy[q] = slide ? back*fty : hy;
        b.hz[q] = slide ? back*ftz : hz;
    }
    else
    {
        // A lane of the rare branches keeps its history for the full pass
        const bool rare = edge | slide;
        b.again[q] = rare ? 1.0 : 0.0;
        b.hx[q] = rare ? b.hx[q] : hx;
        b.hy[q] = rare ? b.hy[q] : hy;
        b.hz[q] = rare ? b.hz[q] : hz;
    }

    b.fx[q] = fn*nx + ftx;
    b.fy[q] = fn*ny + fty;
    b.fz[q] = fn*nz + ftz;
    // torque -n x F_t = F_t x n, at the lever arms a_i and a_j
    const double tcx = fty*nz - ftz*ny, tcy = ftz*nx - ftx*nz, tcz = ftx*ny - fty*nx;
    b.tix[q] = ai*tcx;
    b.tiy[q] = ai*tcy;
    b.tiz[q] = ai*tcz;
    b.tjx[q] = aj*tcx;
    b.tjy[q] = aj*tcy;
    b.tjz[q] = aj*tcz;
    b.delta[q] = delta;
}

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
__attribute__((target_clones("avx512f", "avx2", "default")))
#endif
void commonLanes(PairBlock& b, std::size_t n, double dtHistory)
{
    const double h = 0.5*dtHistory;
    for (std::size_t q = 0; q < n; ++q) lane<false>(b, q, h, dtHistory);
}

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
__attribute__((target_clones("avx512f", "avx2", "default")))
#endif
void fullLanes(PairBlock& b, std::size_t n, double dtHistory)
{
    const double h = 0.5*dtHistory;
    for (std::size_t q = 0; q < n; ++q) lane<true>(b, q, h, dtHistory);
}

// The lanes in two passes: every lane by the common branches, then the
// flagged ones, gathered into a second block, in full
void lanes(PairBlock& b, std::size_t n, double dtHistory)
{
    commonLanes(b, n, dtHistory);
    std::size_t idx[PairBlock::size];
    std::size_t m = 0;
    for (std::size_t q = 0; q < n; ++q)
    {
        idx[m] = q;
        m += b.again[q] != 0;
    }
    if (m == 0) return;
    PairBlock c;
    for (std::size_t p = 0; p < m; ++p)
    {
        const std::size_t q = idx[p];
        c.dx[p] = b.dx[q]; c.dy[p] = b.dy[q]; c.dz[p] = b.dz[q];
        c.ri[p] = b.ri[q]; c.rj[p] = b.rj[q]; c.imSum[p] = b.imSum[q];
        c.vx[p] = b.vx[q]; c.vy[p] = b.vy[q]; c.vz[p] = b.vz[q];
        c.wix[p] = b.wix[q]; c.wiy[p] = b.wiy[q]; c.wiz[p] = b.wiz[q];
        c.wjx[p] = b.wjx[q]; c.wjy[p] = b.wjy[q]; c.wjz[p] = b.wjz[q];
        c.hx[p] = b.hx[q]; c.hy[p] = b.hy[q]; c.hz[p] = b.hz[q];
        c.twoEstar[p] = b.twoEstar[q]; c.stOverSn[p] = b.stOverSn[q];
        c.dampN[p] = b.dampN[q]; c.dampT[p] = b.dampT[q]; c.mu[p] = b.mu[q];
    }
    fullLanes(c, m, dtHistory);
    for (std::size_t p = 0; p < m; ++p)
    {
        const std::size_t q = idx[p];
        b.hx[q] = c.hx[p]; b.hy[q] = c.hy[p]; b.hz[q] = c.hz[p];
        b.fx[q] = c.fx[p]; b.fy[q] = c.fy[p]; b.fz[q] = c.fz[p];
        b.tix[q] = c.tix[p]; b.tiy[q] = c.tiy[p]; b.tiz[q] = c.tiz[p];
        b.tjx[q] = c.tjx[p]; b.tjy[q] = c.tjy[p]; b.tjz[q] = c.tjz[p];
        b.delta[q] = c.delta[p];
    }
}

} // namespace

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
__attribute__((target_clones("avx512f", "avx2", "default")))
#endif
bool overlapBeyond(const PairBlock& b, std::size_t n, double maxOverlapRatio)
{
    // (a 64-bit flag, as wide as the doubles compared: an int one kept the
    // loop from running several lanes at once)
    std::int64_t bad = 0;
    for (std::size_t q = 0; q < n; ++q)
    {
        const double dist2 = b.dx[q]*b.dx[q] + b.dy[q]*b.dy[q] + b.dz[q]*b.dz[q];
        const double limit = maxOverlapRatio*(b.ri[q] < b.rj[q] ? b.ri[q] : b.rj[q]);
        bad |= static_cast<std::int64_t>(b.delta[q] > limit) | static_cast<std::int64_t>(!(dist2 > 0));
    }
    return bad != 0;
}

void hertzMindlinBlock(PairBlock& b, std::size_t n, double dtHistory)
{
#if defined(__x86_64__) || defined(__SSE__)
    const unsigned int csr = _mm_getcsr();
    const unsigned int allMasked = 0x1f80u;   // the six exception mask bits
    if ((csr & allMasked) == allMasked)
    {
        lanes(b, n, dtHistory);
        return;
    }
    _mm_setcsr(csr | allMasked);
    lanes(b, n, dtHistory);
    _mm_setcsr(csr);   // the masks and the status flags as they were
#else
    std::fenv_t env;
    std::feholdexcept(&env);
    lanes(b, n, dtHistory);
    std::fesetenv(&env);
#endif
}

} // namespace dem
