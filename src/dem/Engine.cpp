// dem::Engine: set-up (materials, walls, settings), stepping (velocity Verlet),
// observers and diagnostics. The other parts of the class: EngineTimeStep.cpp
// (the time step's stability limit), EngineParticles.cpp (insertion, removal,
// ghosts, per-particle arrays), EngineNeighbours.cpp (neighbour and wall lists,
// sorting), EngineForces.cpp (pair forces), EngineWallForces.cpp (wall contacts:
// selection, forces, records), PairBlock.cpp and Integrate.cpp (the vectorised
// kernels), EngineMultirate.cpp (multirate stepping),
// Restart.cpp (save/load).
#include "dem/EngineInternal.hpp"
#include "dem/Integrate.hpp"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <sstream>

namespace dem {

namespace {

using detail::fail;
using detail::str;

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

void Engine::setWallDisplacement(int patch, const Vec3& d)
{
    if (patch < 0 || static_cast<std::size_t>(patch) >= walls_.nPatches())
        fail("setWallDisplacement: patch index ", patch, " is outside the allowed range [0, ",
            walls_.nPatches(), ")");
    if (!d.allFinite())
        fail("setWallDisplacement: displacement of patch '", walls_.patches[patch].name, "' is not finite");
    const Vec3 delta = d - walls_.patches[patch].displacement;
    for (std::size_t t = 0; t < walls_.nTriangles(); ++t)
    {
        if (walls_.patchOf[t] != patch) continue;
        walls_.a[t] += delta;
        walls_.b[t] += delta;
        walls_.c[t] += delta;
    }
    walls_.patches[patch].displacement = d;
    invalidate();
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

void Engine::setTimeStep(double dt)
{
    if (!(dt > 0) || !std::isfinite(dt))
        fail("time step dt = ", dt, " s is not allowed (must be > 0)");
    dt_ = dt;
    dtChecked_ = false;
}

void Engine::ensureReady()
{
    if (!(dt_ > 0)) fail("time step not set: call setTimeStep(dt) with dt > 0 s before step()");
    if (external_ && (fExt_.size() != x_.size() || tExt_.size() != x_.size()))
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
    if (mr_.active) fail("step/run: a multirate block is running (multirateStep until endMultirate)");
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
    static_assert(sizeof(Vec3) == 3*sizeof(double), "Vec3 is three packed doubles");
    static_assert(sizeof(std::array<float, 3>) == 3*sizeof(float), "three packed floats");
    const auto components = [](auto& vec) { return reinterpret_cast<double*>(vec.data()); };
    const std::size_t n = nOwned_;
    IntegrateArrays a;
    a.n = n;
    a.x = components(x_);
    a.v = components(v_);
    a.w = components(w_);
    a.f = components(f_);
    a.t = components(t_);
    a.fe = external_ ? components(fExt_) : nullptr;
    a.te = external_ ? components(tExt_) : nullptr;
    a.im = invMass_.data();
    a.r = r_.data();
    a.xb = listValid_ ? reinterpret_cast<const float*>(xBuild_.data()) : nullptr;
    for (int c = 0; c < 3; ++c)
    {
        a.o[c] = buildOrigin_[c];
        a.g[c] = gravity_[c];
    }
    a.h = 0.5*dt_;
    a.dt = dt_;
    double maxD2 = maxDisp2_;
    double bad = 0;
    if (n > 0)
    {
        integrateParticles(a, closing, opening, S == Stage::KickKickDrift, maxD2, bad);
    }
    if (opening) maxDisp2_ = maxD2;
    if (S == Stage::KickKickDrift) forcesZeroed_ = true;
    // NaN positions must not reach the cell computation.
    if (bad != 0 || std::isnan(bad) || !std::isfinite(maxD2))
    {
        for (std::size_t i = 0; i < n; ++i)
        {
            if (!x_[i].allFinite() || !v_[i].allFinite() || !w_[i].allFinite()) numericalTrouble(i);
        }
    }
}

void Engine::numericalTrouble(std::size_t i) const
{
    fail("numerical trouble at step ", stepCount_ + 1, " (t = ", time_, " s): particle id ", id_[i],
        " (index ", i, ") has position ", str(x_[i]), ", velocity ", str(v_[i]),
        " and angular velocity ", str(w_[i]), ", which are not all finite; cause: the integration "
        "diverged (too large dt = ", dt_, " s for the contact stiffness, or a non-finite external "
        "force ", str(extForce(i)), "); reduce dt or check the external forces");
}

void Engine::overlapTrouble(std::int32_t i, std::int32_t j, double delta, bool wall) const
{
    const double rMinPair = wall ? r_[i] : std::min(r_[i], r_[j]);
    std::ostringstream other;
    const int matJ = wall ? walls_.patches[walls_.patchOf[j]].material : mat_[j];
    if (wall)
        other << "wall patch '" << walls_.patches[walls_.patchOf[j]].name << "' face "
              << walls_.faceOf[j];
    else
        other << "particle id " << id_[j] << " at " << str(x_[j]);
    // The approach speed the overlap implies (the kinetic energy now plus the
    // elastic energy 8/15 E* sqrt(R*) delta^5/2 stored in the contact), and at it
    // the Hertz contact time: a contact resolved by enough steps that still goes
    // this deep is beyond the elastic law's range at that speed; one resolved by
    // few steps overshoots because the step is too large.
    const double speed = wall ? v_[i].norm() : (v_[i] - v_[j]).norm();
    const double mi = 1/invMass_[i];
    const double mStar = wall ? mi : contact::effectiveMass(mi, 1/invMass_[j]);
    const double rStar = wall ? r_[i] : contact::effectiveRadius(r_[i], r_[j]);
    const contact::PairCoefficients& c = materials_.coefficients(mat_[i], matJ);
    std::ostringstream cause;
    cause.precision(3);
    if (c.normal == NormalLaw::HertzMindlin)
    {
        const double elastic = 8.0/15.0*c.Estar*std::sqrt(rStar)*std::pow(delta, 2.5);
        const double v0 = std::sqrt(speed*speed + 2*elastic/mStar);
        const double steps = contact::hertzContactTime(mStar, rStar, c.Estar, v0)/dt_;
        if (steps >= 10)
        {
            cause << "cause: the overlap implies an approach speed of " << v0 << " m/s (kinetic"
                     " plus elastic energy), which the step resolves by " << steps << " steps: if"
                     " the bodies came together at that speed, the impact is beyond the elastic"
                     " law's range (an elastic Hertz impact at it reaches "
                  << 100*contact::hertzMaxOverlap(mStar, rStar, c.Estar, v0)/rMinPair
                  << " % of the radius; no elasto-plastic law is available): lower the particles'"
                     " speed, or raise " << settings_.names.maxOverlapRatio << " to accept such"
                     " overlaps; if they were placed overlapping (inserted, injected or moved),"
                     " place them apart";
        }
        else
        {
            cause << "cause: dt = " << dt_ << " s resolves the contact at the approach speed this"
                     " overlap implies (" << v0 << " m/s) by only " << steps << " steps, so it"
                     " overshoots; reduce dt (or raise " << settings_.names.impactSpeed << " to at least "
                  << v0 << " m/s), or raise E, or raise " << settings_.names.maxOverlapRatio;
        }
    }
    else
    {
        cause << "cause: contact too soft for the speed, or dt = " << dt_ << " s too large;"
                 " reduce dt, raise the stiffness, or raise " << settings_.names.maxOverlapRatio;
    }
    fail("numerical trouble at step ", stepCount_ + 1, " (t = ", time_, " s): particle id ", id_[i],
        " (index ", i, ") at ", str(x_[i]), " with speed ", speed, " m/s overlaps ", other.str(),
        " by ", delta, " m = ", 100*delta/rMinPair, " % of the radius ", rMinPair, " m (limit ",
        100*settings_.maxOverlapRatio, " %); ", cause.str());
}

// ================================================================ observers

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

void Engine::enableExternal()
{
    external_ = true;
    fExt_.assign(x_.size(), Vec3::Zero());
    tExt_.assign(x_.size(), Vec3::Zero());
}

std::size_t Engine::memoryBytes() const
{
    std::size_t perParticle = 0;
    forEachParticleArray(*this, [&](auto&& a) { perParticle += a.bytes(); });
    auto bytes = [](const auto& v) { return v.capacity()*sizeof(v[0]); };
    return perParticle + bytes(xBuild_) + bytes(nbCount_)
         + bytes(nb_) + bytes(wallList_) + bytes(pending_) + bytes(pendingById_)
         + bytes(contacts_) + bytes(contactXi_) + bytes(prevOfParticle_) + bytes(prevCarry_)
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
