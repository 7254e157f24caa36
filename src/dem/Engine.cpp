#include "dem/EngineInternal.hpp"
#include "dem/Grid.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <iostream>
#include <limits>
#include <random>
#include <sstream>
#include <unordered_map>
#include <unordered_set>

namespace dem {

namespace {

using detail::fail;
using detail::str;

bool contains3(const std::array<std::int32_t, 3>& a, std::int32_t v)
{
    return a[0] == v || a[1] == v || a[2] == v;
}

bool shareVertex(const std::array<std::int32_t, 3>& a, const std::array<std::int32_t, 3>& b)
{
    return contains3(b, a[0]) || contains3(b, a[1]) || contains3(b, a[2]);
}

} // namespace

// ===================================================================== setup

Engine::Engine(const EngineSettings& settings)
:
    settings_(settings),
    warn_([](const std::string& m) { std::cerr << "dem warning: " << m << '\n'; })
{
    if (!(settings_.skin >= 0) || !std::isfinite(settings_.skin))
        fail("EngineSettings::skin = ", settings_.skin, " m is not allowed (must be >= 0; 0 = automatic)");
    if (!(settings_.maxOverlapRatio > 0 && settings_.maxOverlapRatio < 1))
        fail("EngineSettings::maxOverlapRatio = ", settings_.maxOverlapRatio,
            " is outside the allowed range (0, 1)");
    if (!(settings_.wallSmoothAngleDeg >= 0 && settings_.wallSmoothAngleDeg < 90))
        fail("EngineSettings::wallSmoothAngleDeg = ", settings_.wallSmoothAngleDeg,
            " is outside the allowed range [0, 90)");
    setTimeStepRules(settings_.timeStep);
}

int Engine::addMaterial(const Material& m)
{
    if (materials_.size() >= 65535)
        fail("addMaterial: too many materials (at most 65535)");
    dtChecked_ = false;
    return materials_.add(m);
}

void Engine::setPairProperties(int a, int b, const PairProperties& p)
{
    materials_.setPair(a, b, p);
    dtChecked_ = false;
}

int Engine::addWallPatch
(
    const std::string& name, int material,
    const std::vector<Vec3>& points,
    const std::vector<std::vector<int>>& faces
)
{
    materials_.checkIndex(material, ("wall patch '" + name + "'").c_str());
    const int p = walls_.addPatch(name, material, points, faces);
    invalidate();
    dtChecked_ = false;
    return p;
}

int Engine::addWallTriangles
(
    const std::string& name, int material,
    const std::vector<Vec3>& points,
    const std::vector<std::array<int, 3>>& triangles,
    const std::vector<int>& faceOfTriangle
)
{
    materials_.checkIndex(material, ("wall patch '" + name + "'").c_str());
    const int p = walls_.addPatch(name, material, points, triangles, faceOfTriangle);
    invalidate();
    dtChecked_ = false;
    return p;
}

void Engine::setWallVelocity(int patch, const Vec3& v)
{
    if (patch < 0 || static_cast<std::size_t>(patch) >= walls_.nPatches())
        fail("setWallVelocity: patch index ", patch, " is outside the allowed range [0, ",
            walls_.nPatches(), ")");
    if (!v.allFinite())
        fail("setWallVelocity: velocity of patch '", walls_.patches[patch].name, "' is not finite");
    walls_.patches[patch].velocity = v;
}

void Engine::setTimeStepRules(const TimeStepRules& r)
{
    if (!(r.rayleighFraction > 0 && r.rayleighFraction <= 1))
        fail("TimeStepRules::rayleighFraction f_R = ", r.rayleighFraction,
            " is outside the allowed range (0, 1]");
    if (r.stepsPerContact < 1)
        fail("TimeStepRules::stepsPerContact N_c = ", r.stepsPerContact, " is not allowed (must be >= 1)");
    if (!(r.impactSpeed >= 0) || !std::isfinite(r.impactSpeed))
        fail("TimeStepRules::impactSpeed = ", r.impactSpeed, " m/s is not allowed (must be >= 0)");
    settings_.timeStep = r;
    dtChecked_ = false;
}

// ================================================================ particles

void Engine::resizeParticles(std::size_t n)
{
    forEachParticleArray(*this, [n](auto&& a) { a.resize(n); });
}

std::size_t Engine::appendOwned()
{
    // A new owned particle goes before the ghosts: append a slot and rotate
    // it to index nOwned_ (the ghosts keep their order).
    const std::size_t n = x_.size();
    resizeParticles(n + 1);
    const std::size_t i = nOwned_;
    if (i < n)
    {
        forEachParticleArray(*this, [i](auto&& a) { a.rotateLastTo(i); });
        for (PendingHistory& p : pending_)
        {
            if (p.i >= static_cast<std::int32_t>(i)) ++p.i;
            if (p.j >= static_cast<std::int32_t>(i)) ++p.j;
        }
    }
    forEachParticleArray(*this, [i](auto&& a) { a.resetEntry(i); });
    ++nOwned_;
    return i;
}

void Engine::setIdSequence(std::int64_t first, std::int64_t stride)
{
    if (first < 0 || stride < 1)
        fail("setIdSequence: first id ", first, " and stride ", stride,
            " are not allowed (need first >= 0, stride >= 1)");
    nextId_ = first;
    idStride_ = stride;
}

std::int64_t Engine::insertParticle
(
    const Vec3& x, double radius, int material, const Vec3& v, const Vec3& w,
    std::int64_t id
)
{
    materials_.checkIndex(material, "insertParticle");
    if (!(radius > 0) || !std::isfinite(radius))
        fail("insertParticle: radius = ", radius, " m is not allowed (must be > 0)");
    if (!x.allFinite() || !v.allFinite() || !w.allFinite())
        fail("insertParticle: position ", str(x), ", velocity ", str(v), " or angular velocity ",
            str(w), " is not finite");
    if (fExt_.size() != x_.size() || tExt_.size() != x_.size())
        fail("external force/torque arrays were resized to ", fExt_.size(), "/", tExt_.size(),
            " entries by the caller (must stay at the particle count ", x_.size(), ")");
    invalidate();
    const std::size_t i = appendOwned();
    const double rho = materials_[material].density;
    x_[i] = x;
    v_[i] = v;
    w_[i] = w;
    r_[i] = radius;
    invMass_[i] = 1.0/Sphere::mass(rho, radius);
    if (id >= 0)
    {
        id_[i] = id;
    }
    else
    {
        id_[i] = nextId_;
        nextId_ += idStride_;
    }
    mat_[i] = static_cast<std::uint16_t>(material);
    dtChecked_ = false;
    return id_[i];
}

std::vector<std::int64_t> Engine::insertParticles
(
    const std::vector<Vec3>& x, const std::vector<double>& radius, int material, const Vec3& v
)
{
    if (x.size() != radius.size())
        fail("insertParticles: ", x.size(), " positions but ", radius.size(), " radii (must be equal)");
    std::vector<std::int64_t> ids;
    ids.reserve(x.size());
    const std::size_t n = x_.size() + x.size();
    forEachParticleArray(*this, [n](auto&& a) { a.reserve(n); });
    for (std::size_t k = 0; k < x.size(); ++k)
    {
        ids.push_back(insertParticle(x[k], radius[k], material, v));
    }
    return ids;
}

std::vector<std::int64_t> Engine::insertRandom(const RandomInsertion& s)
{
    materials_.checkIndex(s.material, "insertRandom");
    if (!(s.radiusMin > 0) || !(s.radiusMax >= s.radiusMin) || !std::isfinite(s.radiusMax))
        fail("insertRandom: radius range [", s.radiusMin, ", ", s.radiusMax,
            "] m is not allowed (need 0 < radiusMin <= radiusMax)");
    if (s.count < 0)
        fail("insertRandom: count = ", s.count, " is not allowed (must be >= 0)");
    for (int d = 0; d < 3; ++d)
    {
        if (!(s.boxMax[d] - s.boxMin[d] > 2*s.radiusMax))
            fail("insertRandom: box ", str(s.boxMin), " - ", str(s.boxMax),
                " is too small for radius ", s.radiusMax, " m (each side must exceed 2 r)");
    }

    // Hash grid over the box with cells >= the largest contact distance.
    double rAll = s.radiusMax;
    for (const double r : r_) rAll = std::max(rAll, r);
    const double h = 2*rAll;
    CellMap<std::vector<std::pair<Vec3, double>>> grid;
    const Vec3 lo = s.boxMin - Vec3::Constant(2*rAll), hi = s.boxMax + Vec3::Constant(2*rAll);
    for (std::size_t i = 0; i < x_.size(); ++i)
    {
        if ((x_[i].array() >= lo.array()).all() && (x_[i].array() <= hi.array()).all())
        {
            grid[cellKey(x_[i], s.boxMin, h)].push_back({x_[i], r_[i]});
        }
    }

    std::mt19937_64 rng(s.seed);
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    std::vector<Vec3> pos;
    std::vector<double> rad;
    for (int n = 0; n < s.count; ++n)
    {
        const double r = s.radiusMin + (s.radiusMax - s.radiusMin)*u01(rng);
        bool placed = false;
        for (int attempt = 0; attempt < s.maxAttemptsPerParticle && !placed; ++attempt)
        {
            Vec3 p;
            for (int d = 0; d < 3; ++d)
            {
                p[d] = s.boxMin[d] + r + (s.boxMax[d] - s.boxMin[d] - 2*r)*u01(rng);
            }
            const CellKey k = cellKey(p, s.boxMin, h);
            bool free = true;
            for (std::int64_t dx = -1; dx <= 1 && free; ++dx)
            for (std::int64_t dy = -1; dy <= 1 && free; ++dy)
            for (std::int64_t dz = -1; dz <= 1 && free; ++dz)
            {
                const auto it = grid.find({{k[0] + dx, k[1] + dy, k[2] + dz}});
                if (it == grid.end()) continue;
                for (const auto& q : it->second)
                {
                    const double d = r + q.second;
                    if ((q.first - p).squaredNorm() < d*d) { free = false; break; }
                }
            }
            if (free)
            {
                grid[k].push_back({p, r});
                pos.push_back(p);
                rad.push_back(r);
                placed = true;
            }
        }
        if (!placed)
            fail("insertRandom: placed only ", n, " of ", s.count, " particles (radius up to ",
                s.radiusMax, " m) in box ", str(s.boxMin), " - ", str(s.boxMax), " after ",
                s.maxAttemptsPerParticle, " attempts for one particle: the volume fraction is too high;"
                " enlarge the box or insert fewer particles");
    }
    return insertParticles(pos, rad, s.material, s.velocity);
}

void Engine::removeParticles(std::vector<std::int32_t> indices)
{
    std::sort(indices.begin(), indices.end());
    indices.erase(std::unique(indices.begin(), indices.end()), indices.end());
    if (indices.empty()) return;
    if (indices.front() < 0 || static_cast<std::size_t>(indices.back()) >= nOwned_)
        fail("removeParticles: index ", indices.front() < 0 ? indices.front() : indices.back(),
            " is outside the allowed range [0, ", nOwned_, ") of owned particles");
    invalidate();

    const std::size_t n = x_.size();
    std::vector<std::int32_t> oldToNew(n, 0);
    for (const std::int32_t i : indices) oldToNew[i] = -1;
    std::int32_t k = 0;
    for (std::size_t i = 0; i < n; ++i)
    {
        if (oldToNew[i] >= 0) oldToNew[i] = k++;
    }
    forEachParticleArray(*this, [&](auto&& a) { a.compact(oldToNew); });

    std::size_t m = 0;
    for (const PendingHistory& p : pending_)
    {
        if (oldToNew[p.i] >= 0 && oldToNew[p.j] >= 0)
        {
            PendingHistory q = p;
            q.i = oldToNew[p.i];
            q.j = oldToNew[p.j];
            pending_[m++] = q;
        }
    }
    pending_.resize(m);

    m = 0;
    for (std::size_t c = 0; c < contacts_.size(); ++c)
    {
        const std::int32_t ni = oldToNew[contacts_[c].particle];
        if (ni < 0)
        {
            pendingEnded_.push_back(contacts_[c].contactId);
            continue;
        }
        contacts_[m] = contacts_[c];
        contacts_[m].particle = ni;
        contactXi_[m] = contactXi_[c];
        ++m;
    }
    contacts_.resize(m);
    contactXi_.resize(m);
    nOwned_ -= indices.size();
    dtChecked_ = false;
    if (reorderHook_) reorderHook_(oldToNew);
}

// =================================================================== ghosts

void Engine::setGhosts(const std::vector<ParticleState>& ghosts)
{
    invalidate();
    // Histories that touch a ghost are kept by id.
    std::size_t m = 0;
    const std::int32_t first = static_cast<std::int32_t>(nOwned_);
    for (const PendingHistory& p : pending_)
    {
        if (p.i >= first || p.j >= first)
        {
            if (p.i < first || p.j < first)
                pendingById_.push_back({id_[p.i], id_[p.j], Vec3(p.xi[0], p.xi[1], p.xi[2])});
            continue;
        }
        pending_[m++] = p;
    }
    pending_.resize(m);
    // Ghost slots start from the initial values.
    resizeParticles(nOwned_);
    const std::size_t n = nOwned_ + ghosts.size();
    forEachParticleArray(*this, [n](auto&& a) { a.reserve(n); });
    resizeParticles(n);
    for (std::size_t k = 0; k < ghosts.size(); ++k)
    {
        const ParticleState& g = ghosts[k];
        materials_.checkIndex(g.material, "setGhosts");
        if (!(g.radius > 0) || !g.x.allFinite())
            fail("setGhosts: ghost id ", g.id, " has radius ", g.radius, " m and position ",
                str(g.x), " (need a radius > 0 and a finite position)");
        const std::size_t i = nOwned_ + k;
        x_[i] = g.x;
        v_[i] = g.v;
        w_[i] = g.w;
        r_[i] = g.radius;
        const double rho = materials_[g.material].density;
        invMass_[i] = 1.0/Sphere::mass(rho, g.radius);
        id_[i] = g.id;
        mat_[i] = static_cast<std::uint16_t>(g.material);
    }
    dtChecked_ = false;
}

void Engine::updateGhosts(const Vec3* x, const Vec3* v, const Vec3* w)
{
    const std::size_t n = x_.size();
    double maxD2 = maxDisp2_;
    const bool track = listValid_ && xBuild_.size() == n;
    for (std::size_t i = nOwned_, k = 0; i < n; ++i, ++k)
    {
        x_[i] = x[k];
        v_[i] = v[k];
        w_[i] = w[k];
        if (track)
        {
            const Vec3 d = x_[i] - buildOrigin_ - Vec3(xBuild_[i][0], xBuild_[i][1], xBuild_[i][2]);
            maxD2 = std::max(maxD2, d.squaredNorm());
        }
    }
    maxDisp2_ = maxD2;
}

ParticleState Engine::particleState(std::size_t i) const
{
    if (i >= nOwned_) fail("particleState: index ", i, " is not an owned particle (< ", nOwned_, ")");
    ParticleState s;
    s.id = id_[i];
    s.x = x_[i];
    s.v = v_[i];
    s.w = w_[i];
    s.f = f_[i];
    s.t = t_[i];
    s.fExt = fExt_[i];
    s.tExt = tExt_[i];
    s.radius = r_[i];
    s.material = mat_[i];
    return s;
}

std::int32_t Engine::adoptParticle(const ParticleState& s)
{
    if (s.id < 0) fail("adoptParticle: id ", s.id, " is not allowed (must be >= 0)");
    insertParticle(s.x, s.radius, s.material, s.v, s.w, s.id);
    const std::size_t i = nOwned_ - 1;
    f_[i] = s.f;
    t_[i] = s.t;
    fExt_[i] = s.fExt;
    tExt_[i] = s.tExt;
    return static_cast<std::int32_t>(i);
}

std::vector<PairHistory> Engine::pairHistoriesOf(const std::vector<std::int64_t>& ids) const
{
    std::unordered_set<std::int64_t> want(ids.begin(), ids.end());
    std::vector<PairHistory> out;
    for (const PairHistory& h : pairHistories())
    {
        if (want.count(h.idA) || want.count(h.idB)) out.push_back(h);
    }
    for (const PairHistory& h : pendingById_)
    {
        if (want.count(h.idA) || want.count(h.idB)) out.push_back(h);
    }
    return out;
}

void Engine::addPairHistories(const std::vector<PairHistory>& h)
{
    invalidate();
    pendingById_.insert(pendingById_.end(), h.begin(), h.end());
}

void Engine::setSkin(double skin)
{
    if (!(skin > 0) || !std::isfinite(skin))
        fail("setSkin: skin = ", skin, " m is not allowed (must be > 0)");
    invalidate();
    skin_ = skin;
}

std::int32_t Engine::indexOf(std::int64_t id) const
{
    for (std::size_t i = 0; i < id_.size(); ++i)
    {
        if (id_[i] == id) return static_cast<std::int32_t>(i);
    }
    return -1;
}

void Engine::setPosition(std::size_t i, const Vec3& x)
{
    if (!x.allFinite()) fail("setPosition: position ", str(x), " is not finite");
    invalidate();
    x_[i] = x;
}

void Engine::setTimeStep(double dt)
{
    if (!(dt > 0) || !std::isfinite(dt))
        fail("time step dt = ", dt, " s is not allowed (must be > 0)");
    dt_ = dt;
    dtChecked_ = false;
}

// ================================================================ time step

TimeStepLimit Engine::stableTimeStep() const
{
    return stableTimeStep(std::vector<double>());
}


std::vector<double> Engine::smallestRadii(const std::vector<double>& minRadius, double& vMax) const
{
    // Smallest radius of each particle material present (or to be inserted).
    std::vector<double> rMin(static_cast<std::size_t>(materials_.size()),
        std::numeric_limits<double>::infinity());
    vMax = 0;
    for (std::size_t i = 0; i < x_.size(); ++i)
    {
        rMin[mat_[i]] = std::min(rMin[mat_[i]], r_[i]);
        vMax = std::max(vMax, v_[i].norm());
    }
    for (std::size_t m = 0; m < minRadius.size() && m < rMin.size(); ++m)
    {
        if (minRadius[m] > 0) rMin[m] = std::min(rMin[m], minRadius[m]);
    }
    return rMin;
}

TimeStepLimit Engine::stableTimeStep(const std::vector<double>& minRadius) const
{
    const TimeStepRules& rules = settings_.timeStep;
    const int nm = materials_.size();
    TimeStepLimit lim;
    lim.dt = std::numeric_limits<double>::infinity();
    lim.reason = "no particle";

    double vMax = 0;
    const std::vector<double> rMin = smallestRadii(minRadius, vMax);
    const double vImp = rules.impactSpeed > 0 ? rules.impactSpeed : 2*vMax;
    auto massOf = [&](int m) { return Sphere::mass(materials_[m].density, rMin[m]); };
    auto consider = [&](double dt, const std::string& why)
    {
        if (dt < lim.dt) { lim.dt = dt; lim.reason = why; }
    };

    std::vector<int> wallMats;
    for (const WallPatch& p : walls_.patches)
    {
        if (std::find(wallMats.begin(), wallMats.end(), p.material) == wallMats.end())
            wallMats.push_back(p.material);
    }

    for (int a = 0; a < nm; ++a)
    {
        if (!std::isfinite(rMin[a])) continue;
        const Material& A = materials_[a];
        std::ostringstream os;
        os.precision(4);
        const double tR = contact::rayleighTime(rMin[a], A.density, A.youngsModulus, A.poissonRatio);
        os << "Rayleigh time T_R = " << tR << " s of material '" << A.name << "' at R_min = "
           << rMin[a] << " m times f_R = " << rules.rayleighFraction;
        consider(rules.rayleighFraction*tR, os.str());

        // Contacts with other particle materials (smallest particles) and walls.
        std::vector<std::pair<int, bool>> partners;
        for (int b = a; b < nm && settings_.particleCollisions; ++b)
        {
            if (std::isfinite(rMin[b])) partners.push_back({b, false});
        }
        for (const int b : wallMats) partners.push_back({b, true});
        for (const auto& pb : partners)
        {
            const int b = pb.first;
            const bool wall = pb.second;
            if (!materials_.hasPair(a, b)) continue;
            const contact::PairCoefficients& c = materials_.coefficients(a, b);
            const PairProperties& pp = materials_.pair(a, b);
            const double mStar = wall ? massOf(a) : contact::effectiveMass(massOf(a), massOf(b));
            const double rStar = wall ? rMin[a] : contact::effectiveRadius(rMin[a], rMin[b]);
            std::ostringstream ws;
            ws.precision(4);
            const std::string pairName = "(" + A.name + ", " + (wall ? "wall " : "") + materials_[b].name + ")";
            if (c.normal == NormalLaw::LinearSpringDashpot)
            {
                const double tc = contact::linearContactTime(mStar, c.kn, pp.restitution);
                ws << "linear contact time t_c = " << tc << " s of pair " << pairName
                   << " divided by N_c = " << rules.stepsPerContact;
                consider(tc/rules.stepsPerContact, ws.str());
            }
            else if (vImp > 0)
            {
                const double tc = contact::hertzContactTime(mStar, rStar, c.Estar, vImp);
                ws << "Hertz contact time t_c = " << tc << " s of pair " << pairName
                   << " at impact speed " << vImp << " m/s divided by N_c = " << rules.stepsPerContact;
                consider(tc/rules.stepsPerContact, ws.str());
            }
        }
    }
    return lim;
}

void Engine::checkTimeStep()
{
    const TimeStepLimit lim = stableTimeStep();
    if (dt_ > lim.dt)
    {
        std::ostringstream os;
        os.precision(4);
        os << "time step dt = " << dt_ << " s exceeds the stable limit " << lim.dt << " s set by the "
           << lim.reason << "; reduce dt to at most " << lim.dt << " s";
        if (settings_.timeStep.warnOnly)
        {
            warn_(os.str());
        }
        else
        {
            fail(os.str(), " (or set TimeStepRules::warnOnly to go on at your own risk)");
        }
    }
    dtChecked_ = true;
}

void Engine::ensureReady()
{
    if (!(dt_ > 0)) fail("time step not set: call setTimeStep(dt) with dt > 0 s before step()");
    if (fExt_.size() != x_.size() || tExt_.size() != x_.size())
        fail("external force/torque arrays have ", fExt_.size(), "/", tExt_.size(),
            " entries but there are ", x_.size(), " particles (do not resize them)");
    if (!walls_.finalized())
    {
        walls_.finalize(settings_.wallSmoothAngleDeg*contact::pi/180);
        wallDispAtBuild_.assign(walls_.nPatches(), Vec3::Zero());
        listValid_ = false;
    }
    if (!dtChecked_)
    {
        // Every pair of materials that can meet needs contact properties.
        const int nm = materials_.size();
        std::vector<char> present(static_cast<std::size_t>(nm), 0);
        for (const std::uint16_t m : mat_) present[m] = 1;
        for (int a = 0; a < nm; ++a)
        {
            if (!present[a]) continue;
            for (int b = 0; b < nm && settings_.particleCollisions; ++b)
            {
                if (present[b] && !materials_.hasPair(a, b))
                    fail("material pair (", materials_[a].name, ", ", materials_[b].name,
                        ") has no contact properties: call setPairProperties(", a, ", ", b, ", ...)");
            }
            for (const WallPatch& p : walls_.patches)
            {
                if (!materials_.hasPair(a, p.material))
                    fail("material pair (", materials_[a].name, ", ", materials_[p.material].name,
                        ") of wall patch '", p.name, "' has no contact properties: call setPairProperties(",
                        a, ", ", p.material, ", ...)");
            }
        }
        checkTimeStep();
    }
    if (!forcesValid_)
    {
        // Forces of the initial state, without advancing any history.
        if (!listValid_) rebuild();
        computeForces(0.0, false);
        forcesValid_ = true;
    }
}

// ================================================================== stepping

void Engine::step()
{
    run(1);
}

void Engine::run(long n)
{
    ensureReady();
    if (n <= 0) return;
    integrate<Stage::KickDrift>();
    for (long s = 0; s < n; ++s)
    {
        walls_.move(dt_);
        double wallDisp2 = 0;
        for (std::size_t p = 0; p < walls_.nPatches(); ++p)
        {
            wallDisp2 = std::max(wallDisp2,
                (walls_.patches[p].displacement - wallDispAtBuild_[p]).squaredNorm());
        }
        if (beforeForces_) beforeForces_();
        const double half = 0.5*skin_;
        if (!listValid_ || std::sqrt(maxDisp2_) + buildTolerance_ > half
         || std::sqrt(wallDisp2) > half)
        {
            rebuild();
        }

        computeForces(dt_, true);
        time_ += dt_;
        ++stepCount_;
        // The wall-contact records of the step are complete once the forces
        // are: observers see them before the velocities move on
        notifyObservers();
        // The closing half kick of this step and, within run(n), the opening
        // half kick and drift of the next one in a single pass (the external
        // forces are the same for both).
        if (s + 1 < n)
        {
            integrate<Stage::KickKickDrift>();
        }
        else
        {
            integrate<Stage::Kick>();
        }
    }
}

template<Engine::Stage S>
void Engine::integrate()
{
    constexpr bool closing = S == Stage::Kick || S == Stage::KickKickDrift;
    constexpr bool opening = S == Stage::KickDrift || S == Stage::KickKickDrift;
    const double h = 0.5*dt_;
    const double dt = dt_;
    const std::size_t n = nOwned_;
    const Vec3 g = gravity_;
    double maxD2 = maxDisp2_;
    Vec3* __restrict x = x_.data();
    Vec3* __restrict v = v_.data();
    Vec3* __restrict w = w_.data();
    Vec3* __restrict f = f_.data();
    Vec3* __restrict t = t_.data();
    const Vec3* __restrict fe = fExt_.data();
    const Vec3* __restrict te = tExt_.data();
    const double* __restrict im = invMass_.data();
    const double* __restrict r = r_.data();
    const std::array<float, 3>* __restrict xb = xBuild_.data();
    const Vec3 o = buildOrigin_;
    const bool track = listValid_;
    double bad = 0;   // 0*x is NaN exactly when x is NaN or infinite
    for (std::size_t i = 0; i < n; ++i)
    {
        const double invI = Sphere::invInertia(im[i], r[i]);
        const Vec3 dv = h*((f[i] + fe[i])*im[i] + g);
        const Vec3 dw = (h*invI)*(t[i] + te[i]);
        if (closing)
        {
            v[i] += dv;
            w[i] += dw;
            bad += 0.0*(x[i].sum() + v[i].sum() + w[i].sum());
        }
        if (opening)
        {
            v[i] += dv;
            w[i] += dw;
            x[i] += dt*v[i];
            if (track)
            {
                const Vec3 d = x[i] - o - Vec3(xb[i][0], xb[i][1], xb[i][2]);
                maxD2 = std::max(maxD2, d.squaredNorm());
            }
        }
        if (S == Stage::KickKickDrift)
        {
            f[i].setZero();
            t[i].setZero();
        }
    }
    if (opening) maxDisp2_ = maxD2;
    if (S == Stage::KickKickDrift) forcesZeroed_ = true;
    // NaN positions must not reach the cell computation.
    if (bad != 0 || std::isnan(bad) || !std::isfinite(maxD2))
    {
        for (std::size_t i = 0; i < n; ++i)
        {
            if (!x[i].allFinite() || !v[i].allFinite() || !w[i].allFinite()) numericalTrouble(i);
        }
    }
}

void Engine::numericalTrouble(std::size_t i) const
{
    fail("numerical trouble at step ", stepCount_ + 1, " (t = ", time_, " s): particle id ", id_[i],
        " (index ", i, ") has position ", str(x_[i]), ", velocity ", str(v_[i]),
        " and angular velocity ", str(w_[i]), ", which are not all finite; cause: the integration "
        "diverged (too large dt = ", dt_, " s for the contact stiffness, or a non-finite external "
        "force ", str(fExt_[i]), "); reduce dt or check the external forces");
}

void Engine::overlapTrouble(std::int32_t i, std::int32_t j, double delta, bool wall) const
{
    const double rMinPair = wall ? r_[i] : std::min(r_[i], r_[j]);
    std::ostringstream other;
    if (wall)
        other << "wall patch '" << walls_.patches[walls_.patchOf[j]].name << "' face "
              << walls_.faceOf[j];
    else
        other << "particle id " << id_[j] << " at " << str(x_[j]);
    fail("numerical trouble at step ", stepCount_ + 1, " (t = ", time_, " s): particle id ", id_[i],
        " (index ", i, ") at ", str(x_[i]), " overlaps ", other.str(), " by ", delta, " m = ",
        100*delta/rMinPair, " % of the radius ", rMinPair, " m (limit ",
        100*settings_.maxOverlapRatio, " %); cause: contact too soft for the impact speed ",
        (wall ? v_[i].norm() : (v_[i] - v_[j]).norm()), " m/s, or dt = ", dt_,
        " s too large; reduce dt, raise E, or raise EngineSettings::maxOverlapRatio");
}

// =================================================================== forces

void Engine::computeForces(double dtHistory, bool commitWalls)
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
    pairForces(dtHistory);
    wallForces(dtHistory, commitWalls);
}

void Engine::pairForces(double dtHistory)
{
    const std::size_t n = x_.size();
    const int nm = materials_.size();
    const contact::PairCoefficients* __restrict tab = materials_.table();
    const Vec3* __restrict x = x_.data();
    const Vec3* __restrict v = v_.data();
    const Vec3* __restrict w = w_.data();
    Vec3* __restrict f = f_.data();
    Vec3* __restrict t = t_.data();
    const double* __restrict r = r_.data();
    const double* __restrict im = invMass_.data();
    const std::uint16_t* __restrict mat = mat_.data();
    const std::uint16_t* __restrict cnt = nbCount_.data();
    Neighbour* __restrict nb = nb_.data();
    const double maxOvl = settings_.maxOverlapRatio;
    const double dt = dt_;

    std::size_t k = 0;
    for (std::size_t i = 0; i < n; ++i)
    {
        const std::size_t end = k + cnt[i];
        if (k == end) continue;
        const Vec3 xi = x[i], vi = v[i], wi = w[i];
        const double ri = r[i], imi = im[i];
        const contact::PairCoefficients* rowTab = tab + static_cast<std::size_t>(mat[i])*nm;
        Vec3 fi = Vec3::Zero(), ti = Vec3::Zero();
        for (; k < end; ++k)
        {
            Neighbour& e = nb[k];
            const std::int32_t j = e.j;
            const Vec3 d = xi - x[j];
            const double sumR = ri + r[j];
            const double dist2 = d.squaredNorm();
            if (dist2 >= sumR*sumR)
            {
                // Not touching: the contact (if any) has ended, forget its history.
                if (e.xi[0] != 0.0f || e.xi[1] != 0.0f || e.xi[2] != 0.0f)
                    e.xi[0] = e.xi[1] = e.xi[2] = 0.0f;
                continue;
            }
            const double rj = r[j];
            // 1/dist, R* = ri rj/sumR and m* = 1/(1/mi + 1/mj) from one
            // division, which runs in parallel with the square root.
            const double imSum = imi + im[j];
            const double inv = 1.0/(dist2*sumR*imSum);
            const double dist = std::sqrt(dist2);
            const double delta = sumR - dist;
            if (delta > maxOvl*std::min(ri, rj) || !(dist2 > 0))
                overlapTrouble(static_cast<std::int32_t>(i), j, delta, false);
            const Vec3 nrm = d*(dist*inv*sumR*imSum);
            const double rStar = ri*rj*(inv*dist2*imSum);
            const double mStar = inv*dist2*sumR;
            const double ai = ri - 0.5*delta, aj = rj - 0.5*delta;
            const Vec3 vrel = vi - v[j] - (ai*wi + aj*w[j]).cross(nrm);
            const contact::PairCoefficients& c = rowTab[mat[j]];
            Vec3 hist(e.xi[0], e.xi[1], e.xi[2]);
            const contact::ContactForce cf =
                contact::contactForce(c, delta, rStar, mStar, nrm, vrel, dtHistory, hist);
            e.xi[0] = static_cast<float>(hist.x());
            e.xi[1] = static_cast<float>(hist.y());
            e.xi[2] = static_cast<float>(hist.z());

            const Vec3 F = cf.fn*nrm + cf.ft;
            fi += F;
            f[j] -= F;
            const Vec3 tc = cf.ft.cross(nrm);   // = -n x F_t
            ti += ai*tc;
            t[j] += aj*tc;
            if (c.rolling == RollingLaw::ConstantTorque)
            {
                const double invIi = Sphere::invInertia(imi, ri), invIj = Sphere::invInertia(im[j], rj);
                const Vec3 M = contact::rollingTorque
                    (c.muR, rStar, cf.fn, wi - w[j], dt, invIi + invIj);
                ti += M;
                t[j] -= M;
            }
        }
        f[i] += fi;
        t[i] += ti;
    }
}

void Engine::selectWallContacts(std::int32_t, std::vector<Candidate>& cands)
{
    dropNeighbourhoodContacts(cands);
    mergeSmoothSurfaces(cands);
}

void Engine::dropNeighbourhoodContacts(std::vector<Candidate>& cands)
{
    // Drop edge and vertex contacts that belong to the neighbourhood of a face
    // contact (the sphere touches that face; the edge/vertex is the same
    // surface): an edge with a face contact on an adjacent triangle, a smooth
    // edge with a face contact on a triangle sharing one of its vertices, a
    // vertex with a face contact on an incident triangle or an edge contact
    // on an incident edge.
    const auto& vid = walls_.vertexId;
    const auto& eid = walls_.edgeId;
    const auto& ev = walls_.edgeVertices;
    const auto& smooth = walls_.edgeSmooth;
    const std::size_t nc = cands.size();
    if (nc > 1)
    {
        std::vector<char>& keep = keepScratch_;
        keep.assign(nc, 1);
        for (std::size_t k = 0; k < nc; ++k)
        {
            const Candidate& ck = cands[k];
            if (ck.region == TrianglePoint::Face) continue;
            if (ck.region <= TrianglePoint::EdgeCA)
            {
                const std::int32_t e = eid[ck.tri][ck.region - 1];
                const std::int32_t v0 = ev[e][0], v1 = ev[e][1];
                for (std::size_t m = 0; m < nc && keep[k]; ++m)
                {
                    if (cands[m].region != TrianglePoint::Face) continue;
                    const auto& tv = vid[cands[m].tri];
                    const bool h0 = contains3(tv, v0), h1 = contains3(tv, v1);
                    if ((h0 && h1) || (smooth[e] && (h0 || h1))) keep[k] = 0;
                }
                // The same edge seen from its other triangle.
                for (std::size_t m = 0; m < k && keep[k]; ++m)
                {
                    if (keep[m] && cands[m].region >= TrianglePoint::EdgeAB
                     && cands[m].region <= TrianglePoint::EdgeCA
                     && eid[cands[m].tri][cands[m].region - 1] == e) keep[k] = 0;
                }
            }
            else
            {
                const std::int32_t vx = vid[ck.tri][ck.region - TrianglePoint::VertexA];
                for (std::size_t m = 0; m < nc && keep[k]; ++m)
                {
                    const Candidate& cm = cands[m];
                    if (cm.region == TrianglePoint::Face)
                    {
                        if (contains3(vid[cm.tri], vx)) keep[k] = 0;
                    }
                    else if (cm.region <= TrianglePoint::EdgeCA)
                    {
                        const std::int32_t e = eid[cm.tri][cm.region - 1];
                        if (ev[e][0] == vx || ev[e][1] == vx) keep[k] = 0;
                    }
                    else if (m < k && keep[m]
                          && vid[cm.tri][cm.region - TrianglePoint::VertexA] == vx)
                    {
                        keep[k] = 0;  // the same vertex seen from another triangle
                    }
                }
            }
        }
        std::size_t m = 0;
        for (std::size_t k = 0; k < nc; ++k)
        {
            if (keep[k]) cands[m++] = cands[k];
        }
        cands.resize(m);
    }
}

void Engine::mergeSmoothSurfaces(std::vector<Candidate>& cands) const
{
    // One contact per smooth surface: of the candidates on connected
    // triangles with normals within the smooth angle, keep the closest.
    const auto& vid = walls_.vertexId;
    if (cands.size() > 1)
    {
        std::sort(cands.begin(), cands.end(), [](const Candidate& p, const Candidate& q)
        {
            return p.dist < q.dist || (p.dist == q.dist && p.tri < q.tri);
        });
        const double cosSmooth = std::cos(settings_.wallSmoothAngleDeg*contact::pi/180);
        std::size_t m = 0;
        for (std::size_t k = 0; k < cands.size(); ++k)
        {
            bool merged = false;
            for (std::size_t a = 0; a < m && !merged; ++a)
            {
                merged = cands[a].normal.dot(cands[k].normal) >= cosSmooth
                      && shareVertex(vid[cands[a].tri], vid[cands[k].tri]);
            }
            if (!merged) cands[m++] = cands[k];
        }
        cands.resize(m);
    }
}

void Engine::wallForces(double dtHistory, bool commitWalls)
{
    prevContacts_.swap(contacts_);
    prevContactXi_.swap(contactXi_);
    contacts_.clear();
    contactXi_.clear();
    ended_.clear();
    const std::uint64_t idSnapshot = nextContactId_;
    if (commitWalls)
    {
        ended_.insert(ended_.end(), pendingEnded_.begin(), pendingEnded_.end());
        pendingEnded_.clear();
    }

    // Walk the wall list (sorted by particle) and the contacts of the previous
    // step (sorted by particle) side by side.
    const std::size_t nOld = prevContacts_.size();
    std::size_t o = 0;
    std::vector<Candidate>& cands = candScratch_;
    std::size_t k = 0;
    const std::size_t nw = wallList_.size();
    while (k < nw)
    {
        const std::int32_t p = wallList_[k].particle;
        std::size_t kEnd = k;
        while (kEnd < nw && wallList_[kEnd].particle == p) ++kEnd;
        while (o < nOld && prevContacts_[o].particle < p) ended_.push_back(prevContacts_[o++].contactId);
        std::size_t oEnd = o;
        while (oEnd < nOld && prevContacts_[oEnd].particle == p) ++oEnd;

        touchingTriangles(p, k, kEnd, cands);
        k = kEnd;
        if (cands.size() > 1) selectWallContacts(p, cands);
        matchedScratch_.assign(oEnd - o, 0);
        for (const Candidate& cd : cands)
        {
            addWallContact(p, cd, matchPreviousContact(cd, r_[p], o, oEnd), oEnd, dtHistory);
        }
        for (std::size_t q = o; q < oEnd; ++q)
        {
            if (!matchedScratch_[q - o]) ended_.push_back(prevContacts_[q].contactId);
        }
        o = oEnd;
    }
    while (o < nOld) ended_.push_back(prevContacts_[o++].contactId);

    if (!commitWalls)
    {
        // Forces only: keep the contact state as it was.
        contacts_.swap(prevContacts_);
        contactXi_.swap(prevContactXi_);
        ended_.clear();
        nextContactId_ = idSnapshot;
    }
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
        const double s = walls_.normal[tri].dot(xp - walls_.a[tri]);
        if (std::abs(s) >= rp) continue;
        const TrianglePoint cp = closestPointOnTriangle
            (xp, walls_.a[tri], walls_.b[tri], walls_.c[tri], walls_.normal[tri]);
        const Vec3 d = xp - cp.point;
        const double d2 = d.squaredNorm();
        if (d2 >= rp*rp) continue;
        Candidate cd;
        cd.tri = tri;
        cd.region = cp.region;
        cd.dist = std::sqrt(d2);
        cd.point = cp.point;
        cd.normal = cd.dist > 0 ? Vec3(d/cd.dist) : Vec3((s >= 0 ? 1.0 : -1.0)*walls_.normal[tri]);
        cands.push_back(cd);
    }
}

std::size_t Engine::matchPreviousContact
(
    const Candidate& cd, double rp, std::size_t q0, std::size_t q1
)
{
    // The same surface contact: normal within 45 degrees, contact point moved
    // less than a radius.
    const double cosMatch = std::cos(contact::pi/4);
    std::size_t best = q1;
    double bestDot = cosMatch;
    for (std::size_t q = q0; q < q1; ++q)
    {
        if (matchedScratch_[q - q0]) continue;
        const double dd = prevContacts_[q].normal.dot(cd.normal);
        if (dd > bestDot && (prevContacts_[q].point - cd.point).squaredNorm() < rp*rp)
        {
            bestDot = dd;
            best = q;
        }
    }
    if (best < q1) matchedScratch_[best - q0] = 1;
    return best;
}

void Engine::addWallContact
(
    std::int32_t p, const Candidate& cd, std::size_t prev, std::size_t noPrev, double dtHistory
)
{
    WallContact wc;
    Vec3 xi = Vec3::Zero();
    if (prev < noPrev)
    {
        wc.contactId = prevContacts_[prev].contactId;
        xi = prevContactXi_[prev];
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
    wc.overlap = delta;
    wc.radius = rp;
    wc.mass = mp;
    contacts_.push_back(wc);
    contactXi_.push_back(xi);
}

void Engine::notifyObservers()
{
    for (WallContactObserver* ob : observers_)
    {
        ob->observe(dt_, contacts_.data(), contacts_.size(), ended_.data(), ended_.size());
    }
}

void Engine::addObserver(WallContactObserver* o)
{
    if (o == nullptr) fail("addObserver: observer is a null pointer");
    if (std::find(observers_.begin(), observers_.end(), o) == observers_.end()) observers_.push_back(o);
}

void Engine::removeObserver(WallContactObserver* o)
{
    observers_.erase(std::remove(observers_.begin(), observers_.end(), o), observers_.end());
}

// ========================================================= neighbour search

void Engine::invalidate()
{
    if (listValid_) extractHistories();
    listValid_ = false;
}

void Engine::extractHistories()
{
    std::size_t k = 0;
    for (std::size_t i = 0; i < nbCount_.size(); ++i)
    {
        for (const std::size_t end = k + nbCount_[i]; k < end; ++k)
        {
            const Neighbour& e = nb_[k];
            if (e.xi[0] != 0.0f || e.xi[1] != 0.0f || e.xi[2] != 0.0f)
                pending_.push_back({static_cast<std::int32_t>(i), e.j, {e.xi[0], e.xi[1], e.xi[2]}});
        }
    }
    nb_.clear();
    wallList_.clear();
    listValid_ = false;
}

void Engine::sortParticles(const CellGrid& grid)
{
    const std::size_t np = x_.size();
    std::vector<std::int32_t> cell(np);
    const std::size_t nCells = grid.cellCount();
    std::vector<std::int32_t> start(nCells + 1, 0);
    for (std::size_t i = 0; i < np; ++i)
    {
        cell[i] = grid.indexOf(x_[i]);
        ++start[cell[i] + 1];
    }
    for (std::size_t c = 0; c < nCells; ++c) start[c + 1] += start[c];
    std::vector<std::int32_t> perm(np), inv(np);
    for (std::size_t i = 0; i < np; ++i)
    {
        const std::int32_t k = start[cell[i]]++;
        perm[k] = static_cast<std::int32_t>(i);
        inv[i] = k;
    }
    bool identity = true;
    for (std::size_t k = 0; k < np && identity; ++k) identity = perm[k] == static_cast<std::int32_t>(k);
    if (identity) return;

    forEachParticleArray(*this, [&](auto&& a) { a.permute(perm); });
    for (PendingHistory& p : pending_)
    {
        p.i = inv[p.i];
        p.j = inv[p.j];
    }
    for (WallContact& c : contacts_) c.particle = inv[c.particle];
    // Keep the wall contacts sorted by particle (with their histories).
    std::vector<std::size_t> order(contacts_.size());
    for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
    std::stable_sort(order.begin(), order.end(), [&](std::size_t p, std::size_t q)
    {
        return contacts_[p].particle < contacts_[q].particle;
    });
    std::vector<WallContact> cs(contacts_.size());
    std::vector<Vec3> xs(contacts_.size());
    for (std::size_t k = 0; k < order.size(); ++k)
    {
        cs[k] = contacts_[order[k]];
        xs[k] = contactXi_[order[k]];
    }
    contacts_.swap(cs);
    contactXi_.swap(xs);
    if (reorderHook_) reorderHook_(inv);
}

void Engine::rebuild()
{
    if (listValid_) extractHistories();
    const std::size_t np = x_.size();
    if (!walls_.finalized())
    {
        walls_.finalize(settings_.wallSmoothAngleDeg*contact::pi/180);
        wallDispAtBuild_.assign(walls_.nPatches(), Vec3::Zero());
    }
    const CellGrid grid = buildGrid();

    if (x_.capacity() > np + np/4 + 64)
        forEachParticleArray(*this, [](auto&& a) { a.shrinkToFit(); });
    // (ghosts keep their order: their owners send their motion in it)
    const bool sorted = settings_.sortParticles && np > 0 && nOwned_ == np;
    if (sorted) sortParticles(grid);

    // Cell ranges of the (now sorted) particles; unsorted: a cell-ordered index.
    const std::size_t nCells = grid.cellCount();
    std::vector<std::int32_t> cellOf(np), cellStart(nCells + 1, 0), order(np);
    for (std::size_t i = 0; i < np; ++i)
    {
        cellOf[i] = grid.indexOf(x_[i]);
        ++cellStart[cellOf[i] + 1];
    }
    for (std::size_t c = 0; c < nCells; ++c) cellStart[c + 1] += cellStart[c];
    {
        std::vector<std::int32_t> fill(cellStart.begin(), cellStart.end() - 1);
        for (std::size_t i = 0; i < np; ++i) order[fill[cellOf[i]]++] = static_cast<std::int32_t>(i);
    }

    buildPairList(grid, cellOf, cellStart, order);
    // The list was filled in cell order; store it in particle order.
    if (!sorted) storePairListByParticle(order);
    if (nb_.capacity() > nb_.size() + nb_.size()/4 + 1024) nb_.shrink_to_fit();
    storeBuildPositions(grid.origin);
    restoreHistories();

    buildWallList(grid, cellStart);
    for (std::size_t p = 0; p < walls_.nPatches(); ++p) wallDispAtBuild_[p] = walls_.patches[p].displacement;
    listValid_ = true;
    ++builds_;
}

CellGrid Engine::buildGrid()
{
    // Grid over the particles' bounding box, cells >= the largest cut-off.
    const std::size_t np = x_.size();
    Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();
    double rMax = 0, rMin = std::numeric_limits<double>::infinity();
    if (np > 0)
    {
        lo = hi = x_[0];
        for (std::size_t i = 0; i < np; ++i)
        {
            if (!x_[i].allFinite()) numericalTrouble(i);
            lo = lo.cwiseMin(x_[i]);
            hi = hi.cwiseMax(x_[i]);
            rMax = std::max(rMax, r_[i]);
            rMin = std::min(rMin, r_[i]);
        }
    }
    if (skin_ <= 0) skin_ = settings_.skin > 0 ? settings_.skin : (np > 0 ? 0.5*rMin : 0.0);
    return CellGrid::covering(lo, hi, std::max(2*rMax + skin_, 1e-300),
        std::max(8.0*static_cast<double>(np), 4096.0));
}

void Engine::buildPairList
(
    const CellGrid& grid, const std::vector<std::int32_t>& cellOf,
    const std::vector<std::int32_t>& cellStart, const std::vector<std::int32_t>& order
)
{
    // Half neighbour list: pair (i, j) stored once, under the particle that
    // comes first in cell order (j later in the same cell or in a later cell).
    const std::size_t np = x_.size();
    const std::array<int, 3>& n = grid.n;
    const std::size_t expect = nb_.capacity();
    nb_.clear();
    nb_.reserve(std::max(expect, np));
    nbCount_.assign(np, 0);
    const double sk = skin_;
    const std::int32_t firstGhost = static_cast<std::int32_t>(nOwned_);
    // Without particle collisions the pair list stays empty
    for (std::size_t oi = 0; oi < np && settings_.particleCollisions; ++oi)
    {
        const std::int32_t i = order[oi];
        const int c = cellOf[i];
        const std::array<int, 3> ci = grid.coordinates(c);
        const int ix = ci[0], iy = ci[1], iz = ci[2];
        const Vec3 xi = x_[i];
        const double ri = r_[i];
        std::size_t count = 0;
        for (int dx = -1; dx <= 1; ++dx)
        {
            const int jx = ix + dx;
            if (jx < 0 || jx >= n[0]) continue;
            for (int dy = -1; dy <= 1; ++dy)
            {
                const int jy = iy + dy;
                if (jy < 0 || jy >= n[1]) continue;
                for (int dz = -1; dz <= 1; ++dz)
                {
                    const int jz = iz + dz;
                    if (jz < 0 || jz >= n[2]) continue;
                    const int cj = grid.index(jx, jy, jz);
                    if (cj < c) continue;
                    const std::int32_t first = cj == c ? static_cast<std::int32_t>(oi) + 1 : cellStart[cj];
                    for (std::int32_t oj = first; oj < cellStart[cj + 1]; ++oj)
                    {
                        const std::int32_t j = order[oj];
                        if (i >= firstGhost && j >= firstGhost) continue;
                        const double cut = ri + r_[j] + sk;
                        if ((x_[j] - xi).squaredNorm() < cut*cut)
                        {
                            nb_.push_back({j, {0.0f, 0.0f, 0.0f}});
                            ++count;
                        }
                    }
                }
            }
        }
        if (count > 65535)
            fail("particle id ", id_[i], " has ", count, " neighbours (at most 65535): the size ratio"
                " of the particles is too large for the cell lists");
        nbCount_[i] = static_cast<std::uint16_t>(count);
    }
}

void Engine::storePairListByParticle(const std::vector<std::int32_t>& order)
{
    const std::size_t np = x_.size();
    std::vector<std::size_t> offsetInCellOrder(np);
    std::size_t k = 0;
    for (std::size_t oi = 0; oi < np; ++oi)
    {
        offsetInCellOrder[order[oi]] = k;
        k += nbCount_[order[oi]];
    }
    std::vector<Neighbour> byParticle;
    byParticle.reserve(nb_.size());
    for (std::size_t i = 0; i < np; ++i)
    {
        for (std::size_t m = 0; m < nbCount_[i]; ++m) byParticle.push_back(nb_[offsetInCellOrder[i] + m]);
    }
    nb_.swap(byParticle);
}

void Engine::storeBuildPositions(const Vec3& lo)
{
    // Positions at build, relative to the grid origin (float; see buildTolerance_).
    const std::size_t np = x_.size();
    buildOrigin_ = lo;
    xBuild_.resize(np);
    double extent = 0;
    for (std::size_t i = 0; i < np; ++i)
    {
        const Vec3 d = x_[i] - lo;
        xBuild_[i] = {static_cast<float>(d.x()), static_cast<float>(d.y()), static_cast<float>(d.z())};
        extent = std::max(extent, d.cwiseAbs().maxCoeff());
    }
    buildTolerance_ = 4*FLT_EPSILON*extent;
    maxDisp2_ = 0;
}

void Engine::restoreHistories()
{
    const std::size_t np = x_.size();
    const std::int32_t firstGhost = static_cast<std::int32_t>(nOwned_);
    // Histories kept by id (ghosts, moved particles) for the pairs present.
    if (!pendingById_.empty())
    {
        std::unordered_map<std::int64_t, std::int32_t> index;
        index.reserve(np);
        for (std::size_t i = 0; i < np; ++i) index.emplace(id_[i], static_cast<std::int32_t>(i));
        for (const PairHistory& ph : pendingById_)
        {
            const auto a = index.find(ph.idA), b = index.find(ph.idB);
            if (a == index.end() || b == index.end()) continue;
            if (a->second >= firstGhost && b->second >= firstGhost) continue;
            pending_.push_back({a->second, b->second, {static_cast<float>(ph.xi.x()),
                static_cast<float>(ph.xi.y()), static_cast<float>(ph.xi.z())}});
        }
        pendingById_.clear();
    }

    // Tangential histories back into the new list.
    if (!pending_.empty())
    {
        std::vector<std::size_t> offset(np + 1, 0);
        for (std::size_t i = 0; i < np; ++i) offset[i + 1] = offset[i] + nbCount_[i];
        for (const PendingHistory& p : pending_)
        {
            for (int side = 0; side < 2; ++side)
            {
                const std::int32_t a = side == 0 ? p.i : p.j, b = side == 0 ? p.j : p.i;
                const float sign = side == 0 ? 1.0f : -1.0f;
                bool found = false;
                for (std::size_t k = offset[a]; k < offset[a + 1]; ++k)
                {
                    if (nb_[k].j == b)
                    {
                        for (int d = 0; d < 3; ++d) nb_[k].xi[d] = sign*p.xi[d];
                        found = true;
                        break;
                    }
                }
                if (found) break;
            }
        }
        pending_.clear();
    }
}

void Engine::buildWallList(const CellGrid& grid, const std::vector<std::int32_t>& cellStart)
{
    wallList_.clear();
    const std::size_t nt = walls_.nTriangles();
    const std::size_t np = x_.size();
    const std::int32_t firstGhost = static_cast<std::int32_t>(nOwned_);   // ghosts feel no walls
    if (nt == 0 || np == 0) return;
    double rMax = 0;
    for (const double r : r_) rMax = std::max(rMax, r);
    const double reach = rMax + skin_;
    const double halfDiag = 0.5*std::sqrt(3.0)*grid.h;

    // Particle order within cells (identity when the particles are sorted).
    std::vector<std::int32_t> order(np), fill(cellStart.begin(), cellStart.end() - 1);
    for (std::size_t i = 0; i < np; ++i) order[fill[grid.indexOf(x_[i])]++] = static_cast<std::int32_t>(i);

    std::vector<WallPair> pairs;
    for (std::size_t t = 0; t < nt; ++t)
    {
        const Vec3& A = walls_.a[t];
        const Vec3& B = walls_.b[t];
        const Vec3& C = walls_.c[t];
        const Vec3 bmin = A.cwiseMin(B).cwiseMin(C) - Vec3::Constant(reach);
        const Vec3 bmax = A.cwiseMax(B).cwiseMax(C) + Vec3::Constant(reach);
        int c0[3], c1[3];
        if (!grid.cellRange(bmin, bmax, c0, c1)) continue;
        const Vec3& nrm = walls_.normal[t];
        for (int ix = c0[0]; ix <= c1[0]; ++ix)
        for (int iy = c0[1]; iy <= c1[1]; ++iy)
        for (int iz = c0[2]; iz <= c1[2]; ++iz)
        {
            const int cell = grid.index(ix, iy, iz);
            if (cellStart[cell] == cellStart[cell + 1]) continue;
            const Vec3 centre = grid.centre(ix, iy, iz);
            if (std::abs(nrm.dot(centre - A)) > halfDiag + reach) continue;
            for (std::int32_t k = cellStart[cell]; k < cellStart[cell + 1]; ++k)
            {
                const std::int32_t i = order[k];
                if (i >= firstGhost) continue;
                const double cut = r_[i] + skin_;
                const Vec3& xi = x_[i];
                if (std::abs(nrm.dot(xi - A)) >= cut) continue;
                const TrianglePoint cp = closestPointOnTriangle(xi, A, B, C);
                if ((xi - cp.point).squaredNorm() < cut*cut)
                    pairs.push_back({i, static_cast<std::int32_t>(t)});
            }
        }
    }

    // Sort by particle (counting sort, stable: triangles stay ascending).
    std::vector<std::int32_t> start(np + 1, 0);
    for (const WallPair& p : pairs) ++start[p.particle + 1];
    for (std::size_t i = 0; i < np; ++i) start[i + 1] += start[i];
    wallList_.resize(pairs.size());
    for (const WallPair& p : pairs) wallList_[start[p.particle]++] = p;
    if (wallList_.capacity() > wallList_.size() + wallList_.size()/4 + 256) wallList_.shrink_to_fit();
}

// ============================================================== diagnostics

double Engine::kineticEnergy() const
{
    double e = 0;
    for (std::size_t i = 0; i < nOwned_; ++i)
    {
        const double m = 1.0/invMass_[i];
        e += 0.5*m*v_[i].squaredNorm() + 0.5*0.4*m*r_[i]*r_[i]*w_[i].squaredNorm();
    }
    return e;
}

std::size_t Engine::memoryBytes() const
{
    std::size_t perParticle = 0;
    forEachParticleArray(*this, [&](auto&& a) { perParticle += a.bytes(); });
    auto bytes = [](const auto& v) { return v.capacity()*sizeof(v[0]); };
    return perParticle + bytes(xBuild_) + bytes(nbCount_)
         + bytes(nb_) + bytes(wallList_) + bytes(pending_) + bytes(pendingById_)
         + bytes(contacts_) + bytes(prevContacts_) + bytes(contactXi_) + bytes(prevContactXi_)
         + bytes(ended_) + bytes(pendingEnded_) + bytes(candScratch_)
         + bytes(keepScratch_) + bytes(matchedScratch_);
}

std::vector<std::pair<std::int64_t, std::int64_t>> Engine::neighbourPairs() const
{
    std::vector<std::pair<std::int64_t, std::int64_t>> out;
    if (!listValid_) return out;
    std::size_t k = 0;
    for (std::size_t i = 0; i < nbCount_.size(); ++i)
    {
        for (const std::size_t end = k + nbCount_[i]; k < end; ++k) out.push_back({id_[i], id_[nb_[k].j]});
    }
    return out;
}

std::vector<PairHistory> Engine::pairHistories() const
{
    std::vector<PairHistory> out;
    auto add = [&](std::int32_t i, std::int32_t j, const float* xi)
    {
        if (xi[0] != 0.0f || xi[1] != 0.0f || xi[2] != 0.0f)
            out.push_back({id_[i], id_[j], Vec3(xi[0], xi[1], xi[2])});
    };
    if (listValid_)
    {
        std::size_t k = 0;
        for (std::size_t i = 0; i < nbCount_.size(); ++i)
        {
            for (const std::size_t end = k + nbCount_[i]; k < end; ++k)
                add(static_cast<std::int32_t>(i), nb_[k].j, nb_[k].xi);
        }
    }
    for (const PendingHistory& p : pending_) add(p.i, p.j, p.xi);
    return out;
}

} // namespace dem
