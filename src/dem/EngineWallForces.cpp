// dem::Engine, wall forces: particle-wall contacts (touching triangles, one
// contact per smooth surface, matched with the previous step's contacts) and
// their records.
#include "dem/EngineInternal.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace dem {
void Engine::selectWallContacts(std::int32_t p, std::vector<Candidate>& cands)
{
    // Particle p touches several triangles (physics 1.5): one contact per
    // smooth surface, the closest point of each connected smooth patch of
    // touched triangles (mergeSmoothSurfaces); then, across sharp edges, the
    // patches whose closest point is no contact of their own are dropped
    // (dropNeighbourhoodContacts). What is left is sorted by distance.
    mergeSmoothSurfaces(cands);
    dropNeighbourhoodContacts(p, cands);
}

void Engine::mergeSmoothSurfaces(std::vector<Candidate>& cands)
{
    // The touched triangles of one smooth surface are connected through the
    // smooth edges between touched triangles, however many rings away from
    // the closest one they lie: the part of the surface inside the sphere is
    // connected, and a path in it that avoids the vertices goes from triangle
    // to triangle through edges. Two triangles of an edge are one surface
    // when the edge is smooth (it has two) or, on an edge of three or more
    // (surfaces that meet, the two sides of a baffle), when their normals are
    // within the smooth angle. Union-find over those edges: the other
    // triangles of each edge of a candidate are looked up among the
    // candidates, sorted by triangle (the wall list is), so O(n log n) for n
    // candidates, no allocation. Each candidate's group is then the triangle
    // of its group's root; keepScratch_ marks the closest candidate of each
    // group (smallest distance, then lowest triangle), the candidates end
    // sorted by distance.
    const std::size_t nc = cands.size();
    const auto& eid = walls_.edgeId;
    const auto& estart = walls_.edgeTriangleStart;
    const auto& etri = walls_.edgeTriangles;
    const auto& smooth = walls_.edgeSmooth;
    const auto byTri = [](const Candidate& a, const Candidate& b) { return a.tri < b.tri; };
    if (!std::is_sorted(cands.begin(), cands.end(), byTri)) std::sort(cands.begin(), cands.end(), byTri);
    for (std::size_t k = 0; k < nc; ++k) cands[k].group = static_cast<std::int32_t>(k);
    const auto root = [&cands](std::int32_t k)
    {
        while (cands[k].group != k)
        {
            cands[k].group = cands[cands[k].group].group;   // path halving
            k = cands[k].group;
        }
        return k;
    };
    // Join candidate k with the candidate on triangle other > cands[k].tri, if any.
    const auto join = [&](std::size_t k, std::int32_t other)
    {
        Candidate key{};
        key.tri = other;
        const auto it = std::lower_bound(cands.begin() + k + 1, cands.end(), key, byTri);
        if (it == cands.end() || it->tri != other) return;
        const std::int32_t ra = root(static_cast<std::int32_t>(k));
        const std::int32_t rb = root(static_cast<std::int32_t>(it - cands.begin()));
        if (ra != rb) cands[std::max(ra, rb)].group = std::min(ra, rb);
    };
    double cosSmooth = 2;   // computed at the first edge of three or more triangles
    for (std::size_t k = 0; k < nc; ++k)
    {
        const std::int32_t t = cands[k].tri;
        for (int s = 0; s < 3; ++s)
        {
            const std::int32_t e = eid[t][s];
            const std::int32_t b = estart[e], n = estart[e + 1] - b;
            if (n == 2)
            {
                // Each edge once, from its lower triangle.
                if (smooth[e] && etri[b] == t) join(k, etri[b + 1]);
            }
            else if (n > 2)
            {
                if (cosSmooth > 1) cosSmooth = std::cos(settings_.wallSmoothAngleDeg*contact::pi/180);
                for (std::int32_t j = b; j < b + n; ++j)
                {
                    const std::int32_t o = etri[j];
                    if (o > t && walls_.normal[t].dot(walls_.normal[o]) >= cosSmooth) join(k, o);
                }
            }
        }
    }
    for (std::size_t k = 0; k < nc; ++k) cands[k].group = root(static_cast<std::int32_t>(k));
    for (std::size_t k = 0; k < nc; ++k) cands[k].group = cands[cands[k].group].tri;

    markClosestOfEachGroup(cands);
}

void Engine::markClosestOfEachGroup(std::vector<Candidate>& cands)
{
    const std::size_t nc = cands.size();
    std::sort(cands.begin(), cands.end(), [](const Candidate& a, const Candidate& b)
    {
        return a.dist < b.dist || (a.dist == b.dist && a.tri < b.tri);
    });
    std::vector<char>& keep = keepScratch_;
    keep.assign(nc, 0);
    for (std::size_t k = 0; k < nc; ++k)
    {
        char first = 1;
        for (std::size_t m = 0; m < k && first; ++m)
        {
            if (keep[m] && cands[m].group == cands[k].group) first = 0;
        }
        keep[k] = first;   // O(n g) for g groups (g = 1 on a smooth wall)
    }
}

void Engine::dropNeighbourhoodContacts(std::int32_t p, std::vector<Candidate>& cands)
{
    // Across sharp edges (the candidates sorted by distance, keepScratch_
    // marking the closest of each smooth patch). The closest point of a patch
    // in an edge or vertex region lies on the patch's border.
    // (1) Behind a convex edge: a closer triangle of another patch contains
    //     that point, so the point is no local minimum of the distance to the
    //     wall: a sphere over the top of a box next to an edge touches the
    //     side's edge too, but the top is closer there. Dropped, unless the
    //     patch lies on the particle's side of that triangle's plane: then
    //     the edge is concave and the sphere presses on both planes (the
    //     contact on the edge continues the face contact it was).
    // (2) The same point: over a convex edge or vertex, the patches on either
    //     side have the same closest point, one contact (the first in order).
    // O(n) per kept edge or vertex contact, O(g^2) for g patches.
    const std::size_t nc = cands.size();
    std::vector<char>& keep = keepScratch_;
    const Vec3 x = x_[p];
    const double rp = r_[p];
    const double tolDist = 1e-9*rp;
    for (std::size_t r = 0; r < nc; ++r)
    {
        const Candidate& cr = cands[r];
        if (!keep[r] || cr.region == TrianglePoint::Face) continue;
        const double tolPoint = 1e-9*rp + 1e-12*cr.point.cwiseAbs().maxCoeff();
        const Vec3 centroid = (walls_.a[cr.tri] + walls_.b[cr.tri] + walls_.c[cr.tri])/3;
        for (std::size_t m = 0; m < r && cands[m].dist < cr.dist - tolDist; ++m)
        {
            const Candidate& cm = cands[m];
            if (cm.group == cr.group) continue;
            const std::int32_t t = cm.tri;
            const Vec3& n = walls_.normal[t];
            const TrianglePoint q = closestPointOnTriangle
                (cr.point, walls_.a[t], walls_.b[t], walls_.c[t], n);
            if ((q.point - cr.point).squaredNorm() > tolPoint*tolPoint) continue;
            const double sx = n.dot(x - cr.point), sc = n.dot(centroid - cr.point);
            const bool concave = sx*sc > 0 && std::abs(sc) > 1e-6*(centroid - cr.point).norm();
            if (!concave)
            {
                keep[r] = 0;
                break;
            }
        }
    }
    for (std::size_t k = 0; k < nc; ++k)
    {
        if (!keep[k]) continue;
        const double tolPoint = 1e-9*rp + 1e-12*cands[k].point.cwiseAbs().maxCoeff();
        for (std::size_t m = 0; m < k && keep[k]; ++m)
        {
            if (keep[m] && (cands[m].point - cands[k].point).squaredNorm() <= tolPoint*tolPoint) keep[k] = 0;
        }
    }
    std::size_t m = 0;
    for (std::size_t k = 0; k < nc; ++k)
    {
        if (keep[k]) cands[m++] = cands[k];
    }
    cands.resize(m);
}

void Engine::wallForces(double dtHistory, bool commitWalls)
{
    // The previous step's contacts are the front of contacts_; with
    // commitWalls the new ones overwrite them as they are read (one array of
    // contact records, not two), else contacts_ stays as it was.
    WallContactPass ps;
    ps.nOld = contacts_.size();
    ps.commit = commitWalls;
    prevCarry_.clear();
    carryHead_ = 0;
    ended_.clear();
    const std::uint64_t idSnapshot = nextContactId_;
    if (commitWalls)
    {
        ended_.insert(ended_.end(), pendingEnded_.begin(), pendingEnded_.end());
        pendingEnded_.clear();
    }

    // Walk the wall list (sorted by particle) and the contacts of the previous
    // step (sorted by particle) side by side. Most particles of the wall list
    // do not reach the plane of any of their triangles (the first test of
    // touchingTriangles): a flat pass over a chunk of entries keeps those
    // that do, without a branch on each, and only their particles are
    // visited. The previous contacts of the others end as those of a particle
    // that left the wall list (endWallContactsOf), which is what the visit
    // would do: no candidates, every previous contact ended.
    std::vector<Candidate>& cands = candScratch_;
    const std::size_t nw = wallList_.size();
    const WallPair* __restrict wl = wallList_.data();
    constexpr std::size_t chunk = 256;
    std::int32_t nearAt[chunk];
    std::int32_t lastP = -1;
    for (std::size_t c0 = 0; c0 < nw; c0 += chunk)
    {
        const std::size_t c1 = std::min(nw, c0 + chunk);
        std::size_t m = 0;
        for (std::size_t k = c0; k < c1; ++k)
        {
            const std::int32_t tri = wl[k].tri;
            const std::int32_t p = wl[k].particle;
            nearAt[m] = static_cast<std::int32_t>(k);
            m += !(std::abs(walls_.normal[tri].dot(x_[p] - walls_.a[tri])) >= r_[p]);
        }
        for (std::size_t q = 0; q < m; ++q)
        {
            const std::size_t kn = static_cast<std::size_t>(nearAt[q]);
            const std::int32_t p = wl[kn].particle;
            if (p == lastP) continue;   // its entries are done
            lastP = p;
            std::size_t k = kn, kEnd = kn + 1;
            while (k > 0 && wl[k - 1].particle == p) --k;
            while (kEnd < nw && wl[kEnd].particle == p) ++kEnd;

            while (nextPrevParticle(ps) < p) endWallContactsOf(ps);
            prevOfParticle_.clear();
            while (nextPrevParticle(ps) == p) prevOfParticle_.push_back(popPrevContact(ps));

            touchingTriangles(p, k, kEnd, cands);
            if (cands.size() > 1) selectWallContacts(p, cands);
            matchedScratch_.assign(prevOfParticle_.size(), 0);
            for (const Candidate& cd : cands)
            {
                addWallContact(p, cd, matchPreviousContact(cd, r_[p]), dtHistory, ps);
            }
            for (std::size_t j = 0; j < prevOfParticle_.size(); ++j)
            {
                if (!matchedScratch_[j]) ended_.push_back(prevOfParticle_[j].contactId);
            }
            if (settings_.zeroSpinAfterWallContact && commitWalls && cands.empty() && !prevOfParticle_.empty())
            {
                w_[p].setZero();
            }
        }
    }
    while (nextPrevParticle(ps) != std::numeric_limits<std::int32_t>::max()) endWallContactsOf(ps);

    if (commitWalls)
    {
        contacts_.resize(ps.write);
        contactXi_.resize(ps.write);
    }
    else
    {
        // Forces only: the contact state is as it was.
        ended_.clear();
        nextContactId_ = idSnapshot;
    }
}

std::int32_t Engine::nextPrevParticle(const WallContactPass& ps) const
{
    if (carryHead_ < prevCarry_.size()) return prevCarry_[carryHead_].particle;
    if (ps.read < ps.nOld) return contacts_[ps.read].particle;
    return std::numeric_limits<std::int32_t>::max();
}

Engine::PrevContact Engine::popPrevContact(WallContactPass& ps)
{
    if (carryHead_ < prevCarry_.size())
    {
        const PrevContact c = prevCarry_[carryHead_++];
        if (carryHead_ == prevCarry_.size())
        {
            prevCarry_.clear();
            carryHead_ = 0;
        }
        else if (carryHead_ >= 64 && 2*carryHead_ >= prevCarry_.size())
        {
            // drop the entries read (the queue stays as short as its content)
            prevCarry_.erase(prevCarry_.begin(), prevCarry_.begin() + static_cast<std::ptrdiff_t>(carryHead_));
            carryHead_ = 0;
        }
        return c;
    }
    return prevInPlace(ps);
}

Engine::PrevContact Engine::prevInPlace(WallContactPass& ps) const
{
    const WallContact& wc = contacts_[ps.read];
    const PrevContact c{wc.contactId, wc.particle, wc.point, wc.normal, contactXi_[ps.read]};
    ++ps.read;
    return c;
}

void Engine::storeWallContact(WallContactPass& ps, const WallContact& wc, const Vec3& xi)
{
    // The slot still holds a previous contact not read yet: it waits in the
    // carry queue (ps.write <= ps.read while previous contacts are left)
    if (ps.read < ps.nOld && ps.read == ps.write) prevCarry_.push_back(prevInPlace(ps));
    if (ps.write < contacts_.size())
    {
        contacts_[ps.write] = wc;
        contactXi_[ps.write] = xi;
    }
    else
    {
        contacts_.push_back(wc);
        contactXi_.push_back(xi);
    }
    ++ps.write;
}

void Engine::endWallContactsOf(WallContactPass& ps)
{
    // The contacts of a particle that touches no wall triangle any more
    const std::int32_t p = nextPrevParticle(ps);
    while (nextPrevParticle(ps) == p) ended_.push_back(popPrevContact(ps).contactId);
    if (settings_.zeroSpinAfterWallContact && ps.commit) w_[p].setZero();
}

void Engine::touchingTriangles
(
    std::int32_t p, std::size_t k0, std::size_t k1, std::vector<Candidate>& cands
) const
{
    const Vec3 xp = x_[p];
    const double rp = r_[p];
    cands.clear();
    for (std::size_t k = k0; k < k1; ++k)
    {
        const std::int32_t tri = wallList_[k].tri;
        const Vec3& A = walls_.a[tri];
        const Vec3& B = walls_.b[tri];
        const Vec3& C = walls_.c[tri];
        const double s = walls_.normal[tri].dot(xp - A);
        if (std::abs(s) >= rp) continue;
        // Out of reach of the triangle's bounding box, hence of the triangle
        // (most of the listed triangles of a fine mesh whose plane the sphere
        // touches). The margin leaves the borderline cases to the exact test.
        const Vec3 lo = A.cwiseMin(B).cwiseMin(C), hi = A.cwiseMax(B).cwiseMax(C);
        if ((lo - xp).cwiseMax(xp - hi).cwiseMax(0.0).squaredNorm() >= (1 + 1e-9)*rp*rp) continue;
        const TrianglePoint cp = closestPointOnTriangle(xp, A, B, C, walls_.normal[tri]);
        const Vec3 d = xp - cp.point;
        const double d2 = d.squaredNorm();
        if (d2 >= rp*rp) continue;
        Candidate cd;
        cd.tri = tri;
        cd.region = cp.region;
        cd.group = -1;
        cd.dist = std::sqrt(d2);
        cd.point = cp.point;
        cd.normal = cd.dist > 0 ? Vec3(d/cd.dist) : Vec3((s >= 0 ? 1.0 : -1.0)*walls_.normal[tri]);
        cands.push_back(cd);
    }
}

std::size_t Engine::matchPreviousContact(const Candidate& cd, double rp)
{
    // The same surface contact: normal within 45 degrees, contact point moved
    // less than a radius.
    const double cosMatch = std::cos(contact::pi/4);
    const std::size_t nq = prevOfParticle_.size();
    std::size_t best = nq;
    double bestDot = cosMatch;
    for (std::size_t q = 0; q < nq; ++q)
    {
        if (matchedScratch_[q]) continue;
        const double dd = prevOfParticle_[q].normal.dot(cd.normal);
        if (dd > bestDot && (prevOfParticle_[q].point - cd.point).squaredNorm() < rp*rp)
        {
            bestDot = dd;
            best = q;
        }
    }
    if (best < nq) matchedScratch_[best] = 1;
    return best;
}

void Engine::addWallContact
(
    std::int32_t p, const Candidate& cd, std::size_t prev, double dtHistory, WallContactPass& ps
)
{
    WallContact wc;
    Vec3 xi = Vec3::Zero();
    if (prev < prevOfParticle_.size())
    {
        wc.contactId = prevOfParticle_[prev].contactId;
        xi = prevOfParticle_[prev].xi;
        wc.isNew = false;
    }
    else
    {
        wc.contactId = nextContactId_++;
        wc.isNew = true;
    }
    const double rp = r_[p];
    const double delta = rp - cd.dist;
    if (delta > settings_.maxOverlapRatio*rp) overlapTrouble(p, cd.tri, delta, true);
    const Vec3 vp = v_[p], wp = w_[p];
    const double mp = 1.0/invMass_[p];
    const std::int32_t patch = walls_.patchOf[cd.tri];
    const WallPatch& wpatch = walls_.patches[patch];
    const Vec3& n = cd.normal;
    const double a = rp - 0.5*delta;
    const Vec3 vrel = vp - a*wp.cross(n) - wpatch.velocity;
    const contact::PairCoefficients& c = materials_.table()
        [static_cast<std::size_t>(mat_[p])*materials_.size() + wpatch.material];
    const contact::ContactForce cf =
        contact::contactForce(c, delta, rp, mp, n, vrel, dtHistory, xi);
    const Vec3 fn = cf.fn*n;
    f_[p] += fn + cf.ft;
    t_[p] += a*cf.ft.cross(n);
    if (c.rolling == RollingLaw::ConstantTorque)
    {
        t_[p] += contact::rollingTorque(c.muR, rp, cf.fn, wp, dt_,
            Sphere::invInertia(invMass_[p], rp));
    }

    wc.particle = p;
    wc.particleId = id_[p];
    wc.patch = patch;
    wc.face = walls_.faceOf[cd.tri];
    wc.point = cd.point;
    wc.normal = n;
    wc.forceNormal = fn;
    wc.forceTangential = cf.ft;
    wc.relVelocity = vrel;
    wc.centreVelocity = vp - wpatch.velocity;
    wc.overlap = delta;
    wc.radius = rp;
    wc.mass = mp;
    if (ps.commit) storeWallContact(ps, wc, xi);
}

} // namespace dem
