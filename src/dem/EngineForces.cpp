// dem::Engine, forces: particle-particle contacts (half list, per-pair law
// table, blocks of touching pairs). The wall contacts are in EngineWallForces.cpp.
#include "dem/EngineInternal.hpp"
#include "dem/PairBlock.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace dem {

// =================================================================== forces

void Engine::computeForces(double dtHistory, bool commitWalls, const std::uint8_t* active)
{
    if (!forcesZeroed_)
    {
        std::fill(f_.begin(), f_.end(), Vec3::Zero());
        std::fill(t_.begin(), t_.end(), Vec3::Zero());
    }
    else if (nOwned_ < x_.size())
    {
        // The fused pass zeroes the owned particles only
        std::fill(f_.begin() + nOwned_, f_.end(), Vec3::Zero());
        std::fill(t_.begin() + nOwned_, t_.end(), Vec3::Zero());
    }
    forcesZeroed_ = false;
    pairForces(dtHistory, nullptr, active);
    wallForces(dtHistory, commitWalls);
}

void Engine::pairForces
(
    double dtHistory, const std::vector<std::array<std::int32_t, 2>>* set, const std::uint8_t* active
)
{
    // Two passes over blocks of touching pairs. The first walks the list
    // entries and keeps those that touch (a short loop without a branch that
    // depends on the contact: a settled bed has about as many entries that do
    // not touch as entries that do, and a branch on each that guesses wrong
    // throws away the long contact computation in flight). When a block is
    // full, pairBlockForces computes its forces, through the vectorised
    // kernel where every pair is Hertz-Mindlin without rolling resistance.
    // The pairs are taken in list order and each particle's own share is
    // summed before it is added, as a single loop would: the forces are the
    // same bit for bit as those of contactForce pair by pair.
    const std::size_t n = x_.size();
    const double* __restrict xd = x_.data()->data();
    const double* __restrict r = r_.data();
    const std::uint16_t* __restrict cnt = nbCount_.data();
    Neighbour* __restrict nb = nb_.data();

    const int nm = materials_.size();
    const contact::PairCoefficients* tab = materials_.table();
    // With one material, whether its law is the kernel's decides for every
    // pair; with several, pairBlockForces decides pair by pair.
    const bool blockLaw = nm > 1 || (nm == 1 && tab[0].normal == NormalLaw::HertzMindlin && tab[0].rolling == RollingLaw::None);

    PairBlock block;   // on the stack for the call (about 45 KB)
    if (nm == 1)
    {
        // One material: every lane has its coefficients (pairBlockForces
        // gathers them per pair otherwise)
        std::fill_n(block.twoEstar, PairBlock::size, tab[0].twoEstar);
        std::fill_n(block.stOverSn, PairBlock::size, tab[0].stOverSn);
        std::fill_n(block.dampN, PairBlock::size, tab[0].dampN);
        std::fill_n(block.dampT, PairBlock::size, tab[0].dampT);
        std::fill_n(block.mu, PairBlock::size, tab[0].mu);
        std::fill_n(block.scalar, PairBlock::size, static_cast<std::uint8_t>(!blockLaw));
    }
    std::size_t nt = 0;

    // Every particle's pairs in turn (list entries k to k + cnt[i]), or those
    // of the set's particles alone (their first entries given)
    const std::size_t count = set ? set->size() : n;
    std::size_t k = 0;
    for (std::size_t idx = 0; idx < count; ++idx)
    {
        std::size_t i = idx;
        if (set)
        {
            i = static_cast<std::size_t>((*set)[idx][0]);
            k = static_cast<std::size_t>((*set)[idx][1]);
        }
        const std::size_t end = k + cnt[i];
        // (as doubles: Vec3 copies go through the stack)
        const double xi0 = xd[3*i], xi1 = xd[3*i + 1], xi2 = xd[3*i + 2];
        const double ri = r[i];
        for (; k < end; ++k)
        {
            Neighbour& e = nb[k];
            const std::int32_t j = e.j;
            const std::size_t j3 = 3*static_cast<std::size_t>(j);
            const double rj = r[j], sumR = ri + rj;
            const double dx = xi0 - xd[j3], dy = xi1 - xd[j3 + 1], dz = xi2 - xd[j3 + 2];
            bool touching = dx*dx + dy*dy + dz*dz < sumR*sumR;
            // Multirate: a pair with a coasting particle cannot touch (its
            // position is that of its step's end, not of now)
            // (no branch on the pair, as for touching)
            if (active) touching = touching & ((active[i] & active[j]) != 0);
            // Not touching: the contact (if any) has ended, forget its history.
            if ((!touching) & ((e.xi[0] != 0.0f) | (e.xi[1] != 0.0f) | (e.xi[2] != 0.0f)))
                e.xi[0] = e.xi[1] = e.xi[2] = 0.0f;
            // The lane is written whether or not the pair touches; only a
            // touching pair moves on to the next one.
            block.i[nt] = static_cast<std::int32_t>(i);
            block.k[nt] = static_cast<std::int32_t>(k);
            block.j[nt] = j;
            block.dx[nt] = dx; block.dy[nt] = dy; block.dz[nt] = dz;
            block.ri[nt] = ri; block.rj[nt] = rj;
            nt += touching;
            if (nt == PairBlock::size)
            {
                pairBlockForces(block, nt, dtHistory, blockLaw);
                nt = 0;
            }
        }
    }
    pairBlockForces(block, nt, dtHistory, blockLaw);
    if (block.owner >= 0)
    {
        f_[block.owner] += Eigen::Map<const Vec3>(block.ownF);
        t_[block.owner] += Eigen::Map<const Vec3>(block.ownT);
    }
}

void Engine::pairBlockForces
(
    PairBlock& b, std::size_t nt, double dtHistory, bool blockLaw
)
{
    const int nm = materials_.size();
    const contact::PairCoefficients* __restrict tab = materials_.table();
    const Vec3* __restrict v = v_.data();
    const Vec3* __restrict w = w_.data();
    Vec3* __restrict f = f_.data();
    Vec3* __restrict t = t_.data();
    const double* __restrict im = invMass_.data();
    const std::uint16_t* __restrict mat = mat_.data();
    Neighbour* __restrict nb = nb_.data();
    const double maxOvl = settings_.maxOverlapRatio;
    const double dt = dt_;

    // The particle's own share, added when its pairs are done
    Eigen::Map<Vec3> ownF(b.ownF), ownT(b.ownT);
    const auto own = [&](std::int32_t i)
    {
        if (i == b.owner) return;
        if (b.owner >= 0)
        {
            f[b.owner] += ownF;
            t[b.owner] += ownT;
        }
        b.owner = i;
        ownF.setZero();
        ownT.setZero();
    };

    // A pair whose law is not the kernel's: ContactLaws.hpp's contactForce
    const auto onePair = [&](std::size_t q)
    {
        const std::int32_t i = b.i[q];
        Neighbour& e = nb[b.k[q]];
        const std::int32_t j = e.j;
        const Vec3 d(b.dx[q], b.dy[q], b.dz[q]);
        const double ri = b.ri[q], rj = b.rj[q], imi = im[i];
        const double sumR = ri + rj;
        const double dist2 = d.squaredNorm();
        // 1/dist, R* = ri rj/sumR and m* = 1/(1/mi + 1/mj) from one
        // division, which runs in parallel with the square root.
        const double imSum = imi + im[j];
        const double inv = 1.0/(dist2*sumR*imSum);
        const double dist = std::sqrt(dist2);
        const double delta = sumR - dist;
        if (delta > maxOvl*std::min(ri, rj) || !(dist2 > 0))
            overlapTrouble(i, j, delta, false);
        const Vec3 nrm = d*(dist*inv*sumR*imSum);
        const double rStar = ri*rj*(inv*dist2*imSum);
        const double mStar = inv*dist2*sumR;
        const double ai = ri - 0.5*delta, aj = rj - 0.5*delta;
        const Vec3 wi = w[i];
        const Vec3 vrel = v[i] - v[j] - (ai*wi + aj*w[j]).cross(nrm);
        const contact::PairCoefficients& c = tab[static_cast<std::size_t>(mat[i])*nm + mat[j]];
        Vec3 hist(e.xi[0], e.xi[1], e.xi[2]);
        const contact::ContactForce cf =
            contact::contactForce(c, delta, rStar, mStar, nrm, vrel, dtHistory, hist);
        e.xi[0] = static_cast<float>(hist.x());
        e.xi[1] = static_cast<float>(hist.y());
        e.xi[2] = static_cast<float>(hist.z());

        own(i);
        const Vec3 F = cf.fn*nrm + cf.ft;
        ownF += F;
        f[j] -= F;
        const Vec3 tc = cf.ft.cross(nrm);   // = -n x F_t
        ownT += ai*tc;
        t[j] += aj*tc;
        if (c.rolling == RollingLaw::ConstantTorque)
        {
            const double invIi = Sphere::invInertia(imi, ri), invIj = Sphere::invInertia(im[j], rj);
            const Vec3 M = contact::rollingTorque
                (c.muR, rStar, cf.fn, wi - w[j], dt, invIi + invIj);
            ownT += M;
            t[j] -= M;
        }
    };
    if (!blockLaw)
    {
        for (std::size_t q = 0; q < nt; ++q) onePair(q);
        return;
    }

    // The rest of each lane: velocities, spins, history and coefficients
    const std::int32_t* __restrict bi = b.i;
    const std::int32_t* __restrict bk = b.k;
    const std::int32_t* __restrict bj = b.j;
    // (read as doubles: Vec3 copies went through the stack, and the loads of
    // their halves waited on the stores)
    const double* __restrict vd = v->data();
    const double* __restrict wd = w->data();
    for (std::size_t q = 0; q < nt; ++q)
    {
        const std::size_t i = static_cast<std::size_t>(bi[q]);
        const Neighbour& e = nb[bk[q]];
        const std::size_t j = static_cast<std::size_t>(bj[q]);
        const std::size_t i3 = 3*i, j3 = 3*j;
        b.imSum[q] = im[i] + im[j];
        b.vx[q] = vd[i3] - vd[j3]; b.vy[q] = vd[i3 + 1] - vd[j3 + 1]; b.vz[q] = vd[i3 + 2] - vd[j3 + 2];
        b.wix[q] = wd[i3]; b.wiy[q] = wd[i3 + 1]; b.wiz[q] = wd[i3 + 2];
        b.wjx[q] = wd[j3]; b.wjy[q] = wd[j3 + 1]; b.wjz[q] = wd[j3 + 2];
        b.hx[q] = e.xi[0]; b.hy[q] = e.xi[1]; b.hz[q] = e.xi[2];
    }
    bool anyScalar = false;
    if (nm > 1)
    {
        for (std::size_t q = 0; q < nt; ++q)
        {
            const contact::PairCoefficients& c =
                tab[static_cast<std::size_t>(mat[bi[q]])*nm + mat[bj[q]]];
            b.twoEstar[q] = c.twoEstar; b.stOverSn[q] = c.stOverSn;
            b.dampN[q] = c.dampN; b.dampT[q] = c.dampT; b.mu[q] = c.mu;
            b.scalar[q] = c.normal != NormalLaw::HertzMindlin || c.rolling != RollingLaw::None;
            anyScalar |= b.scalar[q] != 0;
        }
    }
    hertzMindlinBlock(b, nt, dtHistory);

    // Overlaps beyond the limit (and coincident centres): one test over the
    // block, the pairs looked at in order only when it fails
    if (overlapBeyond(b, nt, maxOvl))
    {
        for (std::size_t q = 0; q < nt; ++q)
        {
            if (b.scalar[q]) continue;
            const double dist2 = b.dx[q]*b.dx[q] + b.dy[q]*b.dy[q] + b.dz[q]*b.dz[q];
            if (b.delta[q] > maxOvl*std::min(b.ri[q], b.rj[q]) || !(dist2 > 0))
                overlapTrouble(bi[q], bj[q], b.delta[q], false);
        }
    }

    if (anyScalar)
    {
        // Pairs of both kinds in the block: in list order, as they come
        for (std::size_t q = 0; q < nt; ++q)
        {
            if (b.scalar[q])
            {
                onePair(q);
                continue;
            }
            const std::int32_t i = bi[q];
            Neighbour& e = nb[bk[q]];
            const std::int32_t j = bj[q];
            e.xi[0] = static_cast<float>(b.hx[q]);
            e.xi[1] = static_cast<float>(b.hy[q]);
            e.xi[2] = static_cast<float>(b.hz[q]);
            own(i);
            const Vec3 F(b.fx[q], b.fy[q], b.fz[q]);
            ownF += F;
            f[j] -= F;
            ownT += Vec3(b.tix[q], b.tiy[q], b.tiz[q]);
            t[j] += Vec3(b.tjx[q], b.tjy[q], b.tjz[q]);
        }
        return;
    }

    // Every lane the kernel's: the running sum of the owner's share in
    // registers, the same additions in the same order as above
    std::int32_t owner = b.owner;
    double ofx = b.ownF[0], ofy = b.ownF[1], ofz = b.ownF[2];
    double otx = b.ownT[0], oty = b.ownT[1], otz = b.ownT[2];
    double* __restrict fd = f->data();
    double* __restrict td = t->data();
    for (std::size_t q = 0; q < nt; ++q)
    {
        const std::int32_t i = bi[q];
        Neighbour& e = nb[bk[q]];
        const std::size_t j3 = 3*static_cast<std::size_t>(bj[q]);
        e.xi[0] = static_cast<float>(b.hx[q]);
        e.xi[1] = static_cast<float>(b.hy[q]);
        e.xi[2] = static_cast<float>(b.hz[q]);
        if (i != owner)
        {
            if (owner >= 0)
            {
                const std::size_t o3 = 3*static_cast<std::size_t>(owner);
                fd[o3] += ofx; fd[o3 + 1] += ofy; fd[o3 + 2] += ofz;
                td[o3] += otx; td[o3 + 1] += oty; td[o3 + 2] += otz;
            }
            owner = i;
            ofx = ofy = ofz = otx = oty = otz = 0;
        }
        const double Fx = b.fx[q], Fy = b.fy[q], Fz = b.fz[q];
        ofx += Fx; ofy += Fy; ofz += Fz;
        fd[j3] -= Fx; fd[j3 + 1] -= Fy; fd[j3 + 2] -= Fz;
        otx += b.tix[q]; oty += b.tiy[q]; otz += b.tiz[q];
        td[j3] += b.tjx[q]; td[j3 + 1] += b.tjy[q]; td[j3 + 2] += b.tjz[q];
    }
    b.owner = owner;
    b.ownF[0] = ofx; b.ownF[1] = ofy; b.ownF[2] = ofz;
    b.ownT[0] = otx; b.ownT[1] = oty; b.ownT[2] = otz;
}

} // namespace dem
