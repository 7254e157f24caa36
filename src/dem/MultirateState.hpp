// The state of multirate stepping (physics 1.7) that dem::Engine keeps
// (EngineMultirate.cpp), and what a block of multirate steps needs to know.
#pragma once

#include "dem/Clearance.hpp"
#include "dem/ParticleArrays.hpp"

#include <array>
#include <cstdint>
#include <vector>

namespace dem {

//- What a block of multirate steps needs to know (Engine::beginMultirate).
struct MultirateBlock
{
    //- No particle moves faster than this during the block [m/s] (checked at
    //  every step of every particle; a faster one stops the run).
    double speedBound = 0;
    //- How far clearances are looked for [m] (> 0): the largest distance one
    //  long step may use. Larger: longer steps, costlier queries.
    double range = 0;
    //- The largest radius of the particles that may appear during the block
    //  [m] at the foreign and injection surfaces (setForeignSurfaces).
    double newcomerRadius = 0;
    //- No particle out of contact accelerates faster than this during the
    //  block [m/s^2] (checked at every step of every particle; a faster one
    //  stops the run). > 0: the pair bound takes the neighbours' motion
    //  relative to each other (SphereLines); 0: each one's speed bound alone.
    double accelBound = 0;
};

struct MultirateState
{
    bool active = false;
    bool planned = false;
    bool newcomers = false;
    bool partial = false;      //!< the lists hold the fine particles only (rebuildFine)
    bool bucketsValid = false; //!< buckets hold every owned particle's index (no removal since)
    std::size_t ownedAtPlan = 0;
    std::vector<std::vector<std::int32_t>> buckets;   //!< per fine step: the particles due then
    long nFine = 0, s = 0;
    long snapEvery = 1, snapStep = 0;
    bool snapWanted = false;   //!< a pair clearance failed on an aged snapshot
    long linesAsked = 0;       //!< choices of a step where the speed bound alone failed a pair clearance, since the last snapshot
    std::int32_t snapEpoch = 0;
    long particleSteps = 0;
    MultirateBlock block;
    double builtCap = 0;
    TriangleClearance walls, foreign, injection;
    std::vector<Vec3> foreignA, foreignB, foreignC, injectionA, injectionB, injectionC;
    bool foreignBuilt = false;
    SphereSnapshot snapshot;
    std::vector<std::int32_t> due, again;
    std::vector<std::uint8_t> touchable;   //!< per particle and ghost: its pairs may touch (fine, ghost)
    std::vector<std::array<std::int32_t, 2>> listedFirst;   //!< rebuildFine's particles, first entries
    std::vector<Vec3> centreScratch, lineP, lineW;
    std::vector<double> radiusScratch, plainScratch, ownScratch;
    // Per particle (registered arrays, made at the first block).
    ParticleArray<std::int32_t>* next = nullptr;   //!< fine step its next step starts at (-1: new)
    ParticleArray<std::int32_t>* steps = nullptr;  //!< fine steps of its current step
    ParticleArray<std::int32_t>* epoch = nullptr;  //!< snapshot of its cached pair gap
    ParticleArray<std::int32_t>* addedAt = nullptr;  //!< spheres added to that snapshot when it was found
    ParticleArray<double>* path = nullptr;         //!< distance moved in the block (bound)
    //- Clearances (centre distance - radius) and the path when found
    ParticleArray<std::array<double, 3>>* clear = nullptr;
    ParticleArray<std::array<double, 3>>* pathAt = nullptr;
    ParticleArray<double>* claim = nullptr;        //!< reach of its current step
    ParticleArray<Vec3>* claimCentre = nullptr;    //!< its position at the step's start
    ParticleArray<std::uint8_t>* listed = nullptr; //!< in the neighbour and wall lists
    ParticleArray<float>* maxDist = nullptr;       //!< caller's limits
    ParticleArray<float>* maxTime = nullptr;
};

} // namespace dem
