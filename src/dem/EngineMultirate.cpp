// dem::Engine, multirate stepping (physics 1.8): block time steps in powers of
// two of the fine step. A particle that cannot touch anything within its step
// coasts through it in one velocity-Verlet step under its external force and
// gravity; the others take the fine step with the contact forces.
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
// allow the step: each neighbour keeps to its line until its time B. A particle that appears during the block
// does so at a foreign surface (the term 2 r_new + V dt + V H keeps coasting
// particles clear of it until their steps end) or at an injection surface
// where multirateRoomFor allows it (out of reach of every coasting step), and
// enters the snapshot; a pair gap found before it came is checked against it.
#include "dem/EngineInternal.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

namespace dem {

namespace {

using detail::fail;
using detail::str;

constexpr double infinity = std::numeric_limits<double>::infinity();

} // namespace

void Engine::setForeignSurfaces
(
    const std::vector<Vec3>& a, const std::vector<Vec3>& b, const std::vector<Vec3>& c
)
{
    if (a.size() != b.size() || a.size() != c.size())
        fail("setForeignSurfaces: ", a.size(), ", ", b.size(), " and ", c.size(),
            " vertices given (one a, b and c per triangle)");
    if (mr_.active) fail("setForeignSurfaces: not during a multirate block");
    mr_.foreignA = a;
    mr_.foreignB = b;
    mr_.foreignC = c;
    mr_.foreignBuilt = false;
}

void Engine::setInjectionSurfaces
(
    const std::vector<Vec3>& a, const std::vector<Vec3>& b, const std::vector<Vec3>& c
)
{
    if (a.size() != b.size() || a.size() != c.size())
        fail("setInjectionSurfaces: ", a.size(), ", ", b.size(), " and ", c.size(),
            " vertices given (one a, b and c per triangle)");
    if (mr_.active) fail("setInjectionSurfaces: not during a multirate block");
    mr_.injectionA = a;
    mr_.injectionB = b;
    mr_.injectionC = c;
    mr_.foreignBuilt = false;
}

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

void Engine::beginMultirate(long nFine, const MultirateBlock& block)
{
    Multirate& m = mr_;
    if (m.active) fail("beginMultirate: a block is running (call endMultirate first)");
    if (nFine < 1) fail("beginMultirate: nFine = ", nFine, " fine steps is not allowed (must be >= 1)");
    if (!(block.speedBound > 0) || !std::isfinite(block.speedBound))
        fail("beginMultirate: speedBound = ", block.speedBound, " m/s is not allowed (must be > 0)");
    if (!(block.range > 0) || !std::isfinite(block.range))
        fail("beginMultirate: range = ", block.range, " m is not allowed (must be > 0)");
    if (!(block.newcomerRadius >= 0) || !std::isfinite(block.newcomerRadius))
        fail("beginMultirate: newcomerRadius = ", block.newcomerRadius, " m is not allowed (must be >= 0)");
    if (!(block.accelBound >= 0) || !std::isfinite(block.accelBound))
        fail("beginMultirate: accelBound = ", block.accelBound, " m/s^2 is not allowed (must be >= 0)");
    for (const WallPatch& p : walls_.patches)
    {
        if (p.velocity.squaredNorm() > 0)
            fail("multirate stepping needs fixed walls, but wall patch '", p.name, "' moves at ",
                str(p.velocity), " m/s; switch ", settings_.names.multirate, " off");
    }
    ensureReady();
    if (!m.next)
    {
        // A particle inserted during a block is due at once (next = -1).
        m.next = &addParticleArray<std::int32_t>("dem:multirate:next", -1);
        m.steps = &addParticleArray<std::int32_t>("dem:multirate:steps", 1);
        m.epoch = &addParticleArray<std::int32_t>("dem:multirate:epoch", -1);
        m.addedAt = &addParticleArray<std::int32_t>("dem:multirate:addedAt", 0);
        m.path = &addParticleArray<double>("dem:multirate:path", 0.0);
        m.clear = &addParticleArray<std::array<double, 3>>("dem:multirate:clearance", {{-1.0, -1.0, -1.0}});
        m.pathAt = &addParticleArray<std::array<double, 3>>("dem:multirate:pathAtClearance", {{-1.0, -1.0, -1.0}});
        m.claim = &addParticleArray<double>("dem:multirate:claim", 0.0);
        m.claimCentre = &addParticleArray<Vec3>("dem:multirate:claimCentre", Vec3::Zero());
        m.listed = &addParticleArray<std::uint8_t>("dem:multirate:listed", 0);
        m.maxDist = &addParticleArray<float>("dem:multirate:maxDistance", std::numeric_limits<float>::max());
        m.maxTime = &addParticleArray<float>("dem:multirate:maxTime", std::numeric_limits<float>::max());
    }
    if (m.builtCap != block.range)
    {
        m.walls.build(walls_.a, walls_.b, walls_.c, block.range);
        m.builtCap = block.range;
        m.foreignBuilt = false;
    }
    if (!m.foreignBuilt)
    {
        m.foreign.build(m.foreignA, m.foreignB, m.foreignC, block.range);
        m.injection.build(m.injectionA, m.injectionB, m.injectionC, block.range);
        m.foreignBuilt = true;
    }
    m.block = block;
    m.nFine = nFine;
    m.s = 0;
    m.planned = false;
    m.bucketsValid = false;
    if (m.buckets.size() < static_cast<std::size_t>(nFine) + 1) m.buckets.resize(static_cast<std::size_t>(nFine) + 1);
    m.newcomers = false;
    // Snapshots often enough that V (t - t_snap) stays within half the range.
    m.snapEvery = 1;
    while (2*m.snapEvery <= nFine && block.speedBound*static_cast<double>(2*m.snapEvery)*dt_ <= 0.5*block.range) m.snapEvery *= 2;
    m.snapStep = -1;
    m.linesAsked = 0;
    ++m.snapEpoch;
    m.next->fill(0);
    m.steps->fill(1);
    m.path->fill(0.0);
    m.epoch->fill(-1);
    m.clear->fill({{-1.0, -1.0, -1.0}});
    m.pathAt->fill({{-1.0, -1.0, -1.0}});
    // Every block starts afresh, whatever the blocks before it did, so that
    // a restart continues like the uninterrupted run: the lists are built at
    // its first step with a fine particle, the caller's limits are unset
    // until the caller sets them (setMultirateLimits) from the block's state
    invalidate();
    m.partial = false;
    m.listed->fill(0);
    m.maxDist->fill(std::numeric_limits<float>::max());
    m.maxTime->fill(std::numeric_limits<float>::max());
    m.active = true;
}

bool Engine::multirateIdle() const
{
    const Multirate& m = mr_;
    return m.active && !m.newcomers && m.bucketsValid && m.buckets[static_cast<std::size_t>(m.s)].empty();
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

const std::vector<std::int32_t>& Engine::multiratePlan()
{
    Multirate& m = mr_;
    if (!m.active) fail("multiratePlan: no multirate block (call beginMultirate first)");
    if (m.planned) fail("multiratePlan: this fine step is planned already (call multirateStep)");
    const long s = m.s;
    // The neighbours' snapshot: at least every snapEvery fine steps, and
    // sooner (every quarter of that at most) where a pair clearance failed on
    // an aged one, as in sand that flies together a fraction of a millimetre
    // apart (validation/elbowExperiment)
    if
    (
        settings_.particleCollisions
     && (m.snapStep < 0 || s % m.snapEvery == 0 || (m.snapWanted && 4*(s - m.snapStep) >= m.snapEvery))
    )
    {
        refreshSnapshot();
    }
    m.due.clear();
    std::int32_t* next = m.next->data();
    const auto newcomer = [&](std::size_t i)
    {
        // Appeared during the block (at a foreign surface)
        next[i] = static_cast<std::int32_t>(s);
        (*m.epoch)[i] = -1;
        (*m.clear)[i] = {{-1.0, -1.0, -1.0}};
        (*m.pathAt)[i] = {{-1.0, -1.0, -1.0}};
        if (settings_.particleCollisions) m.snapshot.add(x_[i], r_[i], id_[i]);
    };
    if (!m.bucketsValid)
    {
        // Every owned particle into the bucket of its next step
        for (auto& b : m.buckets) b.clear();
        for (std::size_t i = 0; i < nOwned_; ++i)
        {
            if (next[i] < 0) newcomer(i);
            if (next[i] == s) m.due.push_back(static_cast<std::int32_t>(i));
            else m.buckets[static_cast<std::size_t>(next[i])].push_back(static_cast<std::int32_t>(i));
        }
        m.bucketsValid = true;
    }
    else
    {
        m.due.swap(m.buckets[static_cast<std::size_t>(s)]);
        // The particles inserted since the last plan follow the owned ones
        for (std::size_t i = m.ownedAtPlan; i < nOwned_; ++i)
        {
            newcomer(i);
            m.due.push_back(static_cast<std::int32_t>(i));
        }
    }
    m.ownedAtPlan = nOwned_;
    m.newcomers = false;
    // The largest aligned step: s a multiple of 2^k, s + 2^k within the block.
    int kAlign = 0;
    while (kAlign < 30 && (s % (2L << kAlign)) == 0 && s + (2L << kAlign) <= m.nFine) ++kAlign;
    for (const std::int32_t i : m.due)
    {
        // The reach from the last step's external force (checked again with
        // the force of this step in multirateCheck)
        const double accel = (extForce(i)*invMass_[i] + gravity_).norm();
        (*m.steps)[i] = kAlign > 0 ? chooseSteps(i, kAlign, accel) : 1;
    }
    m.planned = true;
    return m.due;
}

const std::vector<std::int32_t>& Engine::multirateCheck()
{
    Multirate& m = mr_;
    if (!m.planned) fail("multirateCheck: call multiratePlan first");
    m.again.clear();
    for (const std::int32_t i : m.due)
    {
        const int n = (*m.steps)[i];
        if (n == 1) continue;
        const double H = n*dt_;
        const double accel = (extForce(i)*invMass_[i] + gravity_).norm();
        const double reach = v_[i].norm()*H + 0.5*accel*H*H;
        int level = 0;
        while ((1 << level) < n) ++level;
        RelativeBound rel{-1, level, accel};
        // The caller's limits, set with this step's force (at a block's
        // first step the plan had none), and the clearances with its force
        if (reach <= (*m.maxDist)[i] && H <= (*m.maxTime)[i] && clearOf(i, reach, H, level, rel)) continue;
        int k = 0;
        while ((1 << (k + 1)) < n) ++k;     // one level down, and below if needed
        (*m.steps)[i] = k > 0 ? chooseSteps(i, k, accel) : 1;
        m.again.push_back(i);
    }
    return m.again;
}

void Engine::multirateStep()
{
    Multirate& m = mr_;
    if (!m.active) fail("multirateStep: no multirate block (call beginMultirate first)");
    if (!m.planned)
    {
        if (!multirateIdle()) fail("multirateStep: particles are due at fine step ", m.s, ": call multiratePlan first");
        m.due.clear();
    }
    const double dt = dt_, h = 0.5*dt_, V = m.block.speedBound;
    const Vec3 g = gravity_;
    const long s = m.s;
    std::vector<std::int32_t>& fine = m.again;   // scratch: the fine particles of this step
    fine.clear();
    double maxD2 = maxDisp2_;
    for (const std::int32_t i : m.due)
    {
        const int n = (*m.steps)[i];
        (*m.next)[i] = static_cast<std::int32_t>(s + n);
        (*m.claimCentre)[i] = x_[i];
        if (n == 1)
        {
            // Opening half kick and drift of the fine step
            fine.push_back(i);
            if (m.block.accelBound > 0 && f_[i].squaredNorm() == 0)
            {
                // Out of contact (in one, a particle leaves its line anyway)
                const double a = (extForce(i)*invMass_[i] + g).norm();
                if (a > m.block.accelBound) accelTrouble(i, a);
            }
            const double invI = Sphere::invInertia(invMass_[i], r_[i]);
            v_[i] += h*((f_[i] + extForce(i))*invMass_[i] + g);
            w_[i] += (h*invI)*(t_[i] + extTorque(i));
            const Vec3 dx = dt*v_[i];
            x_[i] += dx;
            (*m.claim)[i] = dx.norm();
            (*m.path)[i] += (*m.claim)[i];
            if (listValid_)
            {
                const Vec3 d = x_[i] - buildOrigin_ - Vec3(xBuild_[i][0], xBuild_[i][1], xBuild_[i][2]);
                maxD2 = std::max(maxD2, d.squaredNorm());
            }
        }
        else
        {
            // A whole velocity-Verlet step under a constant acceleration (no
            // contact force: none can act within the step)
            const double H = n*dt;
            const Vec3 a = extForce(i)*invMass_[i] + g;
            if (m.block.accelBound > 0 && a.norm() > m.block.accelBound) accelTrouble(i, a.norm());
            const double reach = v_[i].norm()*H + 0.5*a.norm()*H*H;
            v_[i] += (0.5*H)*a;
            x_[i] += H*v_[i];
            v_[i] += (0.5*H)*a;
            w_[i] += (H*Sphere::invInertia(invMass_[i], r_[i]))*extTorque(i);
            f_[i].setZero();
            t_[i].setZero();
            (*m.claim)[i] = reach;
            (*m.path)[i] += reach;
            if (!x_[i].allFinite() || !v_[i].allFinite() || !w_[i].allFinite()) numericalTrouble(i);
            if (v_[i].squaredNorm() > V*V) speedTrouble(i);
        }
        m.buckets[static_cast<std::size_t>(s + n)].push_back(i);
    }
    maxDisp2_ = maxD2;
    m.particleSteps += static_cast<long>(m.due.size());

    walls_.move(dt_);
    if (beforeForces_) beforeForces_();
    if (!fine.empty() || !contacts_.empty())
    {
        // The pairs that may touch: of fine particles and ghosts (a coasting
        // particle's position is that of its step's end)
        m.touchable.resize(x_.size(), 0);
        std::fill(m.touchable.begin() + static_cast<std::ptrdiff_t>(nOwned_), m.touchable.end(), 1);
        for (const std::int32_t i : fine) m.touchable[static_cast<std::size_t>(i)] = 1;
        bool unlisted = false;
        for (const std::int32_t i : fine) unlisted = unlisted || !(*m.listed)[i];
        if (unlisted || !listValid_ || std::sqrt(maxDisp2_) + buildTolerance_ > 0.5*skin_)
        {
            // Few fine particles: their own lists; many: the full build
            if (fine.size() <= 64 && skin_ > 0) rebuildFine(fine);
            else
            {
                rebuild();
                m.listed->fill(1);
                m.partial = false;
            }
        }
        if (m.partial)
        {
            // The lists hold the fine particles alone: their forces (and
            // the ghosts', which they push)
            for (const auto& e : m.listedFirst)
            {
                f_[e[0]].setZero();
                t_[e[0]].setZero();
            }
            std::fill(f_.begin() + static_cast<std::ptrdiff_t>(nOwned_), f_.end(), Vec3::Zero());
            std::fill(t_.begin() + static_cast<std::ptrdiff_t>(nOwned_), t_.end(), Vec3::Zero());
            forcesZeroed_ = false;
            pairForces(dt_, &m.listedFirst, m.touchable.data());
            wallForces(dt_, true);
        }
        else
        {
            computeForces(dt_, true, m.touchable.data());
        }
        // All zero again between steps (the ghosts and owned particles may
        // change places before the next)
        for (const std::int32_t i : fine) m.touchable[static_cast<std::size_t>(i)] = 0;
        std::fill(m.touchable.begin() + static_cast<std::ptrdiff_t>(nOwned_), m.touchable.end(), 0);
    }
    else
    {
        // Every particle coasts: nothing touches (the contacts of removed
        // particles end now)
        ended_.swap(pendingEnded_);
        pendingEnded_.clear();
    }
    time_ += dt_;
    ++stepCount_;
    notifyObservers();

    for (const std::int32_t i : fine)
    {
        const double invI = Sphere::invInertia(invMass_[i], r_[i]);
        v_[i] += h*((f_[i] + extForce(i))*invMass_[i] + g);
        w_[i] += (h*invI)*(t_[i] + extTorque(i));
        if (!x_[i].allFinite() || !v_[i].allFinite() || !w_[i].allFinite()) numericalTrouble(i);
        if (v_[i].squaredNorm() > V*V) speedTrouble(i);
    }
    m.planned = false;
    ++m.s;
}

void Engine::rebuildFine(const std::vector<std::int32_t>& fine)
{
    const auto t0 = std::chrono::steady_clock::now();
    Multirate& m = mr_;
    if (listValid_) extractHistories();
    const std::size_t np = x_.size();
    std::vector<std::int32_t> set(fine);
    std::sort(set.begin(), set.end());
    nbCount_.assign(np, 0);
    nb_.clear();
    wallList_.clear();
    m.listed->fill(0);
    m.listedFirst.clear();
    for (const std::int32_t i : set)
    {
        (*m.listed)[i] = 1;
        m.listedFirst.push_back({i, static_cast<std::int32_t>(nb_.size())});
        // Pairs with the later fine particles and with the ghosts
        std::size_t count = 0;
        const auto consider = [&](std::int32_t j)
        {
            const double cut = r_[i] + r_[j] + skin_;
            if ((x_[j] - x_[i]).squaredNorm() < cut*cut)
            {
                nb_.push_back({j, {0.0f, 0.0f, 0.0f}});
                ++count;
            }
        };
        if (settings_.particleCollisions)
        {
            for (const std::int32_t j : set)
            {
                if (j > i) consider(j);
            }
            for (std::size_t j = nOwned_; j < np; ++j) consider(static_cast<std::int32_t>(j));
        }
        if (count > 65535)
            fail("particle id ", id_[i], " has ", count, " neighbours (at most 65535)");
        nbCount_[i] = static_cast<std::uint16_t>(count);
        // Wall triangles within r + skin (the clearance grid lists every
        // triangle within its range, which is larger)
        const double cut = r_[i] + skin_;
        if (cut > m.walls.cap()) fail("rebuildFine: range ", m.walls.cap(), " m below r + skin = ", cut, " m");
        const auto tris = m.walls.near(x_[i]);
        std::vector<std::int32_t> mine(tris.first, tris.second);
        std::sort(mine.begin(), mine.end());
        for (const std::int32_t t : mine)
        {
            const Vec3& A = walls_.a[t];
            if (std::abs(walls_.normal[t].dot(x_[i] - A)) >= cut) continue;
            const TrianglePoint cp = closestPointOnTriangle(x_[i], A, walls_.b[t], walls_.c[t]);
            if ((x_[i] - cp.point).squaredNorm() < cut*cut) wallList_.push_back({i, t});
        }
    }
    Vec3 lo = Vec3::Zero();
    if (np > 0)
    {
        lo = x_[0];
        for (std::size_t i = 0; i < np; ++i) lo = lo.cwiseMin(x_[i]);
    }
    storeBuildPositions(lo);
    restoreHistories();
    for (std::size_t p = 0; p < walls_.nPatches(); ++p) wallDispAtBuild_[p] = walls_.patches[p].displacement;
    listValid_ = true;
    m.partial = true;
    ++builds_;
    buildSeconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void Engine::endMultirate()
{
    Multirate& m = mr_;
    if (!m.active) return;
    if (m.s != m.nFine)
        fail("endMultirate: the block has ", m.nFine, " fine steps, ", m.s, " were taken");
    m.active = false;
    m.planned = false;
    // The global step needs every particle in the lists
    if (m.partial) invalidate();
    m.partial = false;
}

double Engine::contactShare() const
{
    if (nOwned_ == 0) return 0;
    std::size_t n = 0;
    for (std::size_t i = 0; i < nOwned_; ++i)
    {
        if (f_[i].squaredNorm() > 0) ++n;
    }
    return static_cast<double>(n)/static_cast<double>(nOwned_);
}

void Engine::accelTrouble(std::size_t i, double a) const
{
    fail("multirate stepping at step ", stepCount_ + 1, " (t = ", time_, " s): particle id ", id_[i],
        " at ", str(x_[i]), " accelerates at ", a, " m/s^2 out of contact, more than the block's bound ",
        mr_.block.accelBound, " m/s^2 that the pair bound of the neighbours' relative motion"
        " takes (the caller's bound of drag, gravity and the other fluid forces); switch ",
        settings_.names.multirate, " off for this case");
}

void Engine::speedTrouble(std::size_t i) const
{
    fail("multirate stepping at step ", stepCount_ + 1, " (t = ", time_, " s): particle id ", id_[i],
        " at ", str(x_[i]), " moves at ", v_[i].norm(), " m/s, faster than the block's speed bound ",
        mr_.block.speedBound, " m/s that keeps long steps out of contacts (a force beyond the"
        " particles' and the gas's speeds at the start of the step); switch ",
        settings_.names.multirate, " off for this case");
}

} // namespace dem
