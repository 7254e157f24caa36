// dem::Engine, multirate stepping (physics 1.7): whether a particle's step of
// 2^k fine steps is clear of every contact, from its clearances to the walls,
// the foreign surfaces and the neighbours' snapshot, and where an injected
// particle may appear.
//
// The invariant: no contact is entered with a long step. A particle coasts
// for H = 2^k dt only if, with reach = |v| H + |a| H^2/2 (a bound of how far a
// step under a constant acceleration a goes),
//   walls:            distance - r - path >= reach + margin, or the line
//                     x + v s keeps r + margin + |a| H^2/2 from every wall
//                     triangle until H (TriangleClearance::sweepTime)
//   foreign surfaces: distance - r - path >= reach + margin + 2 r_new + V dt + V H
//   other particles:  gap - path          >= reach + margin + V (t + H - t_snap)
// where path is how far it moved since the distances were found, V the
// block's speed bound and gap the smallest |x - c_j| - r - rho_j over the
// snapshot taken at t_snap (c_j where particle j's step began, rho_j = its
// reach + its radius): every particle j stays within rho_j + V (tau - t_snap)
// of c_j, so no two paths meet. Where that fails, the neighbours' lines
// (SphereLines, with a caller's bound of the acceleration out of contact) may
// allow the step: each neighbour keeps to its line until its time B. A
// particle that appears during the block does so at a foreign surface (the
// term 2 r_new + V dt + V H keeps coasting particles clear of it until their
// steps end) or at an injection surface where multirateRoomFor allows it (out
// of reach of every coasting step), and enters the snapshot; a pair gap found
// before it came is checked against it.
#include "dem/EngineInternal.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace dem {

namespace {

constexpr double infinity = std::numeric_limits<double>::infinity();

} // namespace

bool Engine::multirateRoomFor(const Vec3& x, double r, std::int64_t* blocking) const
{
    const Multirate& m = mr_;
    if (!m.active || !settings_.particleCollisions) return true;
    const double V = m.block.speedBound;
    for (std::size_t i = 0; i < nOwned_; ++i)
    {
        const long next = (*m.next)[i];
        if (next <= m.s) continue;
        // Coasting until fine step next, within its reach of where its step
        // began: the new particle, at most V fast, must not reach that ball
        // before then (it would touch a particle whose pairs do not count)
        const double remaining = static_cast<double>(next - m.s)*dt_;
        const double need = r + r_[i] + (*m.claim)[i] + V*remaining + 1e-3*std::min(r, r_[i]);
        if (((*m.claimCentre)[i] - x).squaredNorm() < need*need)
        {
            if (blocking) *blocking = id_[i];
            return false;
        }
    }
    return true;
}

void Engine::refreshSnapshot()
{
    Multirate& m = mr_;
    const std::size_t n = nOwned_;
    m.centreScratch.resize(n);
    m.radiusScratch.resize(n);
    for (std::size_t i = 0; i < n; ++i)
    {
        // Mid-step: where the step began, grown by its reach.
        const bool mid = (*m.next)[i] > m.s;
        m.centreScratch[i] = mid ? (*m.claimCentre)[i] : x_[i];
        m.radiusScratch[i] = r_[i] + (mid ? (*m.claim)[i] : 0.0);
    }
    // The lines where the speed bound alone failed for more than one
    // particle in 32 in the last snapshot's time (dense streams): they cost
    // a pass over every particle, which a dilute flow's few close pairs do
    // not repay
    const bool withLines = m.block.accelBound > 0 && 32*m.linesAsked > static_cast<long>(n);
    m.linesAsked = 0;
    SphereLines lines;
    if (withLines) lines = snapshotLines();
    m.snapshot.build
    (
        m.centreScratch, m.radiusScratch, id_, n, std::max(m.block.range, 1e-12),
        withLines ? &lines : nullptr
    );
    m.snapStep = m.s;
    m.snapWanted = false;
    ++m.snapEpoch;
}

SphereLines Engine::snapshotLines()
{
    // Each particle's line from the snapshot on: its centre and velocity
    // now (a particle in mid-step on its step's parabola), and how long it
    // surely keeps to it on its own: not if it touches something now, else
    // until its line, within A s^2/2, could reach a wall, or a particle
    // appearing at a foreign surface could reach it (physics 1.7)
    Multirate& m = mr_;
    const std::size_t n = nOwned_;
    const double V = m.block.speedBound, A = m.block.accelBound;
    // Up to the next snapshot (an aligned step of at most snapEvery fine
    // steps that starts before it ends by then)
    const double T = static_cast<double>(m.snapEvery)*dt_;
    const double eMax = 0.5*A*T*T;
    const double tSnap = static_cast<double>(m.s)*dt_;
    m.lineP.resize(n);
    m.lineW.resize(n);
    m.plainScratch.resize(n);
    m.ownScratch.resize(n);
    double rMax = 0;
    for (std::size_t i = 0; i < n; ++i) rMax = std::max(rMax, r_[i]);
    const double margin = 1e-3*rMax;
    for (std::size_t i = 0; i < n; ++i)
    {
        Vec3 p = x_[i], w = v_[i];
        const bool mid = (*m.next)[i] > m.s;
        if (mid)
        {
            const int steps = (*m.steps)[i];
            const double H = steps*dt_;
            const double tau = tSnap - static_cast<double>((*m.next)[i] - steps)*dt_;
            const Vec3 a = extForce(i)*invMass_[i] + gravity_;
            const Vec3 v0 = v_[i] - H*a;
            p = (*m.claimCentre)[i] + tau*v0 + (0.5*tau*tau)*a;
            w = v0 + tau*a;
        }
        double own = T;
        if (!mid && f_[i].squaredNorm() > 0) own = 0;
        else
        {
            const double speed = w.norm();
            if (walls_.nTriangles())
            {
                const double d = m.walls.distance(p) - r_[i] - margin - eMax;
                own = std::min(own, d > 0 ? d/std::max(speed, 1e-300) : 0.0);
            }
            // Where particles appear (either kind of surface)
            for (const TriangleClearance* surface : {&m.foreign, &m.injection})
            {
                if (surface->empty()) continue;
                const double d = surface->distance(p) - r_[i] - 2*m.block.newcomerRadius - V*dt_ - margin - eMax;
                own = std::min(own, d > 0 ? d/(speed + V) : 0.0);
            }
        }
        m.lineP[i] = p;
        m.lineW[i] = w;
        m.plainScratch[i] = r_[i];
        m.ownScratch[i] = own;
    }
    SphereLines lines;
    lines.p = &m.lineP;
    lines.w = &m.lineW;
    lines.radius = &m.plainScratch;
    lines.own = &m.ownScratch;
    lines.speedBound = V;
    lines.accelBound = A;
    lines.horizon = T;
    lines.margin = margin;
    return lines;
}

void Engine::queryClearance(std::size_t i, int k)
{
    Multirate& m = mr_;
    const double r = r_[i];
    double d = infinity;
    if (k == 0 && walls_.nTriangles()) d = m.walls.distance(x_[i]) - r;
    if (k == 1 && !m.foreign.empty()) d = m.foreign.distance(x_[i]) - r;
    if (k == 2)
    {
        d = m.snapshot.gap(x_[i], r, id_[i], m.block.range);
        (*m.epoch)[i] = m.snapEpoch;
        (*m.addedAt)[i] = static_cast<std::int32_t>(m.snapshot.added());
    }
    (*m.clear)[i][k] = d;
    (*m.pathAt)[i][k] = (*m.path)[i];
}

bool Engine::clearOf(std::size_t i, double reach, double H, int level, RelativeBound& rel)
{
    Multirate& m = mr_;
    const double V = m.block.speedBound;
    const double margin = 1e-3*r_[i];
    const double t = static_cast<double>(m.s)*dt_, tSnap = static_cast<double>(m.snapStep)*dt_;
    const double needW = reach + margin;
    const double need[3] =
    {
        needW,
        needW + 2*m.block.newcomerRadius + V*dt_ + V*H,
        needW + V*(t + H - tSnap)
    };
    const int kinds = settings_.particleCollisions ? 3 : 2;
    const double path = (*m.path)[i];
    // Round-off allowance of a distance found afresh (1e4 ulps of the
    // coordinates and more)
    const double slack = 1e-9*r_[i];
    for (int k = 0; k < kinds; ++k)
    {
        const bool stale = k == 2 && (*m.epoch)[i] != m.snapEpoch;
        double cached = (*m.clear)[i][k] - (path - (*m.pathAt)[i][k]);
        if (k == 2 && !stale && cached >= need[k] && m.snapshot.added() > static_cast<std::size_t>((*m.addedAt)[i]))
        {
            // Particles that appeared since the gap was found (injected
            // where no coasting step could reach them, but they move on)
            cached = std::min(cached, m.snapshot.gapToAdded(x_[i], r_[i], id_[i],
                static_cast<std::size_t>((*m.addedAt)[i]), m.block.range));
        }
        if (!stale && cached >= need[k]) continue;
        // A distance found afresh would exceed the last one by at most the
        // path since (it is a distance from a point, to fixed triangles or to
        // the same snapshot): if that cannot reach the need, the step fails
        // as the query would, and a particle that takes the fine step near a
        // wall or in a stream does not query at every step
        const bool found = (*m.pathAt)[i][k] >= 0;
        if (!stale && found && (*m.clear)[i][k] + (path - (*m.pathAt)[i][k]) + slack < need[k])
        {
            if (k == 0 && sweptClear(i, H, rel)) continue;
            if (k == 2 && relativeClear(i, level, rel)) continue;
            if (k == 2 && m.s > m.snapStep) m.snapWanted = true;
            return false;
        }
        queryClearance(i, k);
        if ((*m.clear)[i][k] < need[k])
        {
            if (k == 0 && sweptClear(i, H, rel)) continue;
            if (k == 2 && relativeClear(i, level, rel)) continue;
            // The neighbours' snapshot has aged (V (t - t_snap) of the bound):
            // a fresh one may allow the step (multiratePlan renews it)
            if (k == 2 && m.s > m.snapStep) m.snapWanted = true;
            return false;
        }
    }
    return true;
}

bool Engine::relativeClear(std::size_t i, int level, RelativeBound& rel)
{
    // The pair bound from the neighbours' lines (found once per choice of a
    // step: the largest level it allows)
    Multirate& m = mr_;
    if (rel.k < 0)
    {
        ++m.linesAsked;
        if (!m.snapshot.hasLines())
        {
            rel.k = 0;
            return false;
        }
        const double t = static_cast<double>(m.s - m.snapStep)*dt_;
        rel.k = m.snapshot.clearLevels(x_[i], v_[i], rel.accel, r_[i], id_[i], t, dt_, rel.top, 1e-3*r_[i]);
    }
    return level <= rel.k;
}

bool Engine::sweptClear(std::size_t i, double H, RelativeBound& rel)
{
    // The distance alone takes the particle's whole speed towards the
    // nearest wall; along a wall (sliding, grazing, leaving it at a shallow
    // angle) its own path comes much less near: a step is clear if the
    // straight path x + v s keeps r + margin + |a| H^2/2 from every wall
    // triangle until H (the parabola of the step stays within |a| H^2/2 of
    // it), found once per choice for the longest step asked
    if (rel.wallTime < 0)
    {
        const double Htop = std::ldexp(dt_, rel.top);
        const double R = r_[i]*(1 + 1e-3 + 1e-9) + 0.5*rel.accel*Htop*Htop;
        rel.wallTime = mr_.walls.sweepTime(x_[i], v_[i], R, Htop);
    }
    return H <= rel.wallTime;
}

int Engine::chooseSteps(std::size_t i, int kMax, double accel)
{
    Multirate& m = mr_;
    RelativeBound rel{-1, kMax, accel};
    const double speed = v_[i].norm();
    const double maxDist = (*m.maxDist)[i], maxTime = (*m.maxTime)[i];
    for (int k = kMax; k >= 1; --k)
    {
        const double H = std::ldexp(dt_, k);
        if (H > maxTime) continue;
        const double reach = speed*H + 0.5*accel*H*H;
        if (reach > maxDist) continue;
        if (clearOf(i, reach, H, k, rel)) return 1 << k;
    }
    return 1;
}

} // namespace dem
