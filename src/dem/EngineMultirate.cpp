// dem::Engine, multirate stepping (physics 1.7): block time steps in powers of
// two of the fine step. A particle that cannot touch anything within its step
// coasts through it in one velocity-Verlet step under its external force and
// gravity; the others take the fine step with the contact forces.
// Whether a particle's step is clear of every contact (the invariant):
// EngineMultirateClearance.cpp.
#include "dem/EngineInternal.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

namespace dem {

namespace {

using detail::fail;
using detail::str;

//- Triangles (a[k], b[k], c[k]) into A, B, C, between blocks (what names the caller)
void setSurfaces
(
    const char* what, bool active, const std::vector<Vec3>& a, const std::vector<Vec3>& b,
    const std::vector<Vec3>& c, std::vector<Vec3>& A, std::vector<Vec3>& B, std::vector<Vec3>& C
)
{
    if (a.size() != b.size() || a.size() != c.size())
        fail(what, ": ", a.size(), ", ", b.size(), " and ", c.size(), " vertices given (one a, b and c per triangle)");
    if (active) fail(what, ": not during a multirate block");
    A = a;
    B = b;
    C = c;
}

} // namespace

void Engine::setForeignSurfaces
(
    const std::vector<Vec3>& a, const std::vector<Vec3>& b, const std::vector<Vec3>& c
)
{
    setSurfaces("setForeignSurfaces", mr_.active, a, b, c, mr_.foreignA, mr_.foreignB, mr_.foreignC);
    mr_.foreignBuilt = false;
}

void Engine::setInjectionSurfaces
(
    const std::vector<Vec3>& a, const std::vector<Vec3>& b, const std::vector<Vec3>& c
)
{
    setSurfaces("setInjectionSurfaces", mr_.active, a, b, c, mr_.injectionA, mr_.injectionB, mr_.injectionC);
    mr_.foreignBuilt = false;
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
