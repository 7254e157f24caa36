// The DEM engine: polydisperse spheres, rigid triangle walls, Hertz-Mindlin or
// linear contacts per material pair, cell lists with a Verlet skin, velocity-
// Verlet integration, wall-contact records for observers, save/load.
//
// Data layout: structure of arrays, one std::vector per particle quantity.
// Particle indices change when the neighbour list is rebuilt (the particles are
// sorted by cell for memory locality) and on removal; ids never change.
//
// Usage:
//   dem::Engine eng;
//   int glass = eng.addMaterial({"glass", 48e9, 0.2, 2800});
//   int steel = eng.addMaterial({"steel", 200e9, 0.3, 7800});
//   eng.setPairProperties(glass, glass, {0.9, 0.3});
//   eng.setPairProperties(glass, steel, {0.8, 0.4});
//   eng.addWallPatch("bottom", steel, points, polygons);  // faces fanned
//   eng.insertParticle({0, 0, 0.01}, 1e-3, glass);
//   eng.setGravity({0, 0, -9.81});
//   eng.setTimeStep(1e-6);               // checked against stableTimeStep()
//   eng.addObserver(&erosionModel);      // dem::WallContactObserver*
//   for (...) { eng.externalForces()[i] = ...; eng.step(); }
#pragma once

#include "dem/Clearance.hpp"
#include "dem/ContactLaws.hpp"
#include "dem/Error.hpp"
#include "dem/Materials.hpp"
#include "dem/MultirateState.hpp"
#include "dem/ParticleArrays.hpp"
#include "dem/Sphere.hpp"
#include "dem/TimeStep.hpp"
#include "dem/WallContact.hpp"
#include "dem/WallMesh.hpp"

#include <array>
#include <cstdint>
#include <functional>
#include <iosfwd>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace dem {

struct PairBlock;

struct CellGrid;

struct EngineSettings
{
    //- Verlet skin [m]. <= 0: half the smallest particle radius at the first
    //  neighbour-list build.
    double skin = 0;
    //- Overlap beyond this fraction of the smaller radius is numerical trouble.
    double maxOverlapRatio = 0.1;
    //- Wall triangles whose normals differ by less than this [deg] belong to one
    //  smooth surface: a sphere feels one contact with it.
    double wallSmoothAngleDeg = 20;
    //- false: particles do not touch each other (one- and two-way coupled
    //  flows); no neighbour list is built and no particle pair needs contact
    //  properties. Walls act as always.
    bool particleCollisions = true;
    //- A mechanism study, not a model: the angular velocity of a particle is
    //  set to zero at the step its last wall contact ends, so that it leaves the
    //  wall without spin (as the non-rotating parcels of Lagrangian codes do).
    bool zeroSpinAfterWallContact = false;
    //- How the caller's input names the settings that the engine's messages
    //  tell a user to change (a case dictionary's keywords, say)
    struct SettingNames
    {
        std::string maxOverlapRatio = "EngineSettings::maxOverlapRatio";
        std::string warnOnly = "TimeStepRules::warnOnly";
        std::string impactSpeed = "TimeStepRules::impactSpeed";
        std::string multirate = "Engine::beginMultirate";
    };
    SettingNames names;
        //- Sort the particles by cell at every neighbour-list rebuild.
    bool sortParticles = true;
    TimeStepRules timeStep;
};

//- Random insertion in an axis-aligned box without overlaps.
struct RandomInsertion
{
    Vec3 boxMin = Vec3::Zero(), boxMax = Vec3::Zero();  //!< centres stay >= r inside
    int count = 0;
    double radiusMin = 0, radiusMax = 0;   //!< radius uniform in [min, max]
    int material = 0;
    Vec3 velocity = Vec3::Zero();
    std::uint64_t seed = 1;
    int maxAttemptsPerParticle = 1000;
};

//- Tangential history of one particle-particle contact (restart, tests).
struct PairHistory
{
    std::int64_t idA, idB;   //!< persistent ids; xi is the displacement of A relative to B
    Vec3 xi;
};

//- Tangential history of one particle-wall contact, by where it is (a restart
//  on another decomposition, whose walls are numbered otherwise): the next
//  step continues it in the contact it finds at the same place (normal within
//  45 degrees, point within a radius), as from one step to the next.
struct WallHistory
{
    std::int64_t id;   //!< the particle's persistent id
    Vec3 point;        //!< contact point on the wall [m]
    Vec3 normal;       //!< unit normal from the wall towards the particle
    Vec3 xi;           //!< tangential displacement [m]
};

//- The complete state of one particle, to move it from one engine to another
//  (decomposed runs). f, t: contact force and torque of the last step, which
//  the opening half kick of the next step uses.
struct ParticleState
{
    std::int64_t id = -1;
    Vec3 x = Vec3::Zero(), v = Vec3::Zero(), w = Vec3::Zero();
    Vec3 f = Vec3::Zero(), t = Vec3::Zero(), fExt = Vec3::Zero(), tExt = Vec3::Zero();
    double radius = 0;
    int material = 0;
};

//- One way a saved state differs from the setup of the engine it is restored
//  into (Engine::restore).
struct StateDifference
{
    std::string what;    //!< e.g. "material 'sand' youngsModulus"
    std::string saved;   //!< its value in the state
    std::string given;   //!< its value in the engine's setup
    //- true: it cannot change under the particles that the state holds, and the
    //  state is not restored; false: the setup's value is taken
    bool refused = false;
};

class Engine
{
public:
    explicit Engine(const EngineSettings& settings = EngineSettings());

    // ------------------------------------------------------------ setup --

    int addMaterial(const Material& m);
    void setPairProperties(int a, int b, const PairProperties& p);
    const MaterialTable& materials() const { return materials_; }

    //- A rigid wall patch from polygons (fanned into triangles that remember
    //  the polygon index as their face). Returns the patch index.
    int addWallPatch
    (
        const std::string& name, int material,
        const std::vector<Vec3>& points,
        const std::vector<std::vector<int>>& faces
    );
    //- A rigid wall patch from triangles with their face index each.
    int addWallTriangles
    (
        const std::string& name, int material,
        const std::vector<Vec3>& points,
        const std::vector<std::array<int, 3>>& triangles,
        const std::vector<int>& faceOfTriangle
    );
    //- The patch translates with velocity v from now on.
    void setWallVelocity(int patch, const Vec3& v);
    //- Move the patch so that its translation since it was added is d (a
    //  translating wall at a restart from a state of other engines)
    void setWallDisplacement(int patch, const Vec3& d);
    const WallMesh& walls() const { return walls_; }

    void setGravity(const Vec3& g) { gravity_ = g; }
    const Vec3& gravity() const { return gravity_; }

    // ------------------------------------------------------- particles --

    //- Insert one particle; returns its persistent id (id >= 0: that id,
    //  which the caller keeps unique; otherwise the next of the sequence set
    //  by setIdSequence).
    std::int64_t insertParticle
    (
        const Vec3& x, double radius, int material,
        const Vec3& v = Vec3::Zero(), const Vec3& w = Vec3::Zero(),
        std::int64_t id = -1
    );
    //- Ids given from now on: first, first + stride, ... (decomposed runs give
    //  each domain its own residue class, so that ids stay unique).
    void setIdSequence(std::int64_t first, std::int64_t stride);
    //- Insert particles at given positions (one material); returns their ids.
    std::vector<std::int64_t> insertParticles
    (
        const std::vector<Vec3>& x, const std::vector<double>& radius, int material,
        const Vec3& v = Vec3::Zero()
    );
    //- Random positions in a box, no overlap with each other nor with the
    //  particles already there. Throws if a particle cannot be placed.
    std::vector<std::int64_t> insertRandom(const RandomInsertion& spec);

    //- Remove particles by current index (owned particles only). Other ids
    //  stay; wall contacts of removed particles are reported as ended at the
    //  next step.
    void removeParticles(std::vector<std::int32_t> indices);

    // ------------------------------------------ caller's per-particle data --

    //- Register a per-particle array of the caller: size() entries (owned and
    //  ghosts), entry i belongs to the particle at index i through every
    //  insertion, removal, sort, setGhosts and adoptParticle; every new slot
    //  gets `initial`, and load() sets all entries to it (the arrays are not
    //  part of the saved state). The reference stays valid for the engine's
    //  life (also when the engine is moved). Throws if the name is taken.
    template<class T>
    ParticleArray<T>& addParticleArray(const std::string& name, const T& initial = T());
    //- Sort the particles by this key of each particle (a caller's cell
    //  index, so that the caller's per-cell data are walked in order), the
    //  engine's grid order within one key; nullptr: by the grid alone.
    void setSortKey(const ParticleArray<std::int32_t>* key) { sortKey_ = key; }
        //- Called after sortParticles (when it moved particles) and after
    //  removeParticles with the map old index -> new index of the particles
    //  (-1: removed), so that a caller can remap lists of indices it keeps
    //  (entries are remapped, the order of a list is the caller's).
    void setReorderHook(std::function<void(const std::vector<std::int32_t>& oldToNew)> hook)
    {
        reorderHook_ = std::move(hook);
    }

    // ------------------------------------------- decomposed runs: ghosts --
    //
    // In a decomposed run each domain's engine owns the particles of its
    // domain and holds copies, ghosts, of the particles of the neighbouring
    // domains that are near enough to touch its own. Ghosts are the indices
    // [ownedCount(), size()); they take part in the particle-particle contacts
    // of owned particles (the force on the owned particle is computed exactly
    // as if both were owned), but they are not integrated, feel no walls and
    // their own forces are discarded: their owner moves them, and
    // updateGhosts() sets their motion before every force computation (the
    // beforeForces hook). Pairs of two ghosts are not computed. A caller that
    // keeps lists of owned indices (what it sends as ghosts) remaps them in a
    // reorder hook (setReorderHook) or runs the engine with
    // EngineSettings::sortParticles = false. The engine sorts the owned
    // particles only: ghosts keep their order (their owners send their
    // motion in it).

    std::size_t ownedCount() const { return nOwned_; }
    std::size_t ghostCount() const { return x_.size() - nOwned_; }
    //- Replace all ghosts (id, x, v, w, radius, material of each are used).
    //  Tangential histories of owned-ghost contacts are kept by id and apply
    //  again when the same pair is present.
    void setGhosts(const std::vector<ParticleState>& ghosts);
    //- Motion of the ghosts, ghostCount() entries each, in setGhosts() order.
    void updateGhosts(const Vec3* x, const Vec3* v, const Vec3* w);
    //- Called in every step after the drift, before the contact forces.
    void setBeforeForces(std::function<void()> f) { beforeForces_ = std::move(f); }
    //- The state of owned particle i, and the insertion of such a state
    //  (returns its index). The moved particle's wall contacts end.
    ParticleState particleState(std::size_t i) const;
    std::int32_t adoptParticle(const ParticleState& s);
    //- The nonzero tangential histories of the pairs that involve any of ids,
    //  and their insertion (applied at the next neighbour-list build to the
    //  pairs present then).
    std::vector<PairHistory> pairHistoriesOf(const std::vector<std::int64_t>& ids) const;
    void addPairHistories(const std::vector<PairHistory>& h);
    //- The wall contacts of the owned particles after the last step, and
    //  their insertion for owned particles (of ids not held: ignored), with
    //  new contact ids: the next step continues each in the contact it finds
    //  at the same place (not a new impact, its tangential history kept), as
    //  from one step to the next; one it does not find again ends there. A
    //  restart on another decomposition (walls numbered otherwise).
    std::vector<WallHistory> wallHistories() const;
    void addWallHistories(const std::vector<WallHistory>& h);
    //- The contact forces and torques of the adopted particles are those of
    //  their last step (a state of other engines): the next step opens with
    //  them, as the run that wrote them would, instead of computing the
    //  forces of the state first
    void keepAdoptedForces() { forcesValid_ = true; }
    //- The id the next inserted particle gets
    std::int64_t nextId() const { return nextId_; }
    //- Fix the Verlet skin [m] (decomposed runs: every domain the same).
    void setSkin(double skin);

    std::size_t size() const { return x_.size(); }
    const std::vector<Vec3>& positions() const { return x_; }
    const std::vector<Vec3>& velocities() const { return v_; }
    const std::vector<Vec3>& angularVelocities() const { return w_; }
    const std::vector<double>& radii() const { return r_; }
    const std::vector<std::int64_t>& ids() const { return id_; }
    const std::vector<std::uint16_t>& materialIndex() const { return mat_; }
    double mass(std::size_t i) const { return 1.0/invMass_[i]; }
    //- Contact forces and torques of the last step (without external/gravity).
    const std::vector<Vec3>& contactForces() const { return f_; }
    const std::vector<Vec3>& contactTorques() const { return t_; }
    //- Index of a particle by id (linear search), -1 if absent.
    std::int32_t indexOf(std::int64_t id) const;

    void setVelocity(std::size_t i, const Vec3& v) { v_[i] = v; }
    void setAngularVelocity(std::size_t i, const Vec3& w) { w_[i] = w; }
    //- Moving a particle by hand invalidates the neighbour list.
    void setPosition(std::size_t i, const Vec3& x);

    //- Per-particle external force and torque (fluid coupling), applied in the
    //  next step(s) until changed. Indexed like positions(); they follow the
    //  particles when the engine reorders them. The arrays exist from the first
    //  call on (zero): an engine that is never asked for them does not hold them.
    std::vector<Vec3>& externalForces() { if (!external_) enableExternal(); return fExt_; }
    std::vector<Vec3>& externalTorques() { if (!external_) enableExternal(); return tExt_; }

    // ------------------------------------------------------- time step --

    //- Set dt [s]; it is checked against stableTimeStep() at the next step
    //  (and after every insertion or material change).
    void setTimeStep(double dt);
    double timeStep() const { return dt_; }
    //- The largest stable step for the loaded materials and particles (physics 1.6).
    TimeStepLimit stableTimeStep() const;
    //- The same, as if particles of radius minRadius[m] of material m were
    //  present too (particles about to be inserted; entries <= 0 are
    //  ignored), and, for the automatic impact speed (impactSpeed 0: twice
    //  the fastest particle), as if one moved at speedToCome [m/s]
    TimeStepLimit stableTimeStep
    (
        const std::vector<double>& minRadius, double speedToCome = 0
    ) const;
    const EngineSettings& settings() const { return settings_; }
    const TimeStepRules& timeStepRules() const { return settings_.timeStep; }
    void setTimeStepRules(const TimeStepRules& r);
    //- Where warnings go (default: std::cerr).
    void setWarningHandler(std::function<void(const std::string&)> h) { warn_ = std::move(h); }

    // ------------------------------------------------------------ run --

    //- One velocity-Verlet step.
    void step();
    //- n steps (the external forces stay as they are during them).
    void run(long n);

    double time() const { return time_; }
    long stepCount() const { return stepCount_; }

    // ----------------------------------------------- multirate stepping --
    //
    // A block of nFine steps of timeStep() in which each particle takes the
    // step its situation needs (physics 1.7). A particle that cannot touch a
    // wall or another particle within 2^k fine steps (k >= 1, its steps
    // aligned to multiples of 2^k) advances by them at once under its
    // external force and gravity, a velocity-Verlet step of that length: it
    // coasts. A particle within reach of a contact takes the fine step with
    // the contact forces, exactly as step() does, so every contact is entered
    // and resolved at the fine step. Whether it can touch is decided from
    // lower bounds of its distance to the walls (exact up to range), to the
    // other particles (a snapshot of them, every particle moving at most at
    // MultirateBlock::speedBound) and to the foreign surfaces, where
    // particles may appear during the block (processor boundaries). Walls
    // must be fixed. Particles inserted during a block must appear at a
    // foreign surface or at an injection surface where multirateRoomFor
    // allows them; they are due at once. The caller drives each fine step:
    //
    //   eng.beginMultirate(nFine, block);
    //   for (long s = 0; s < nFine; ++s)
    //   {
    //       if (!eng.multirateIdle())
    //       {
    //           // the forces of the due particles for their own steps, until
    //           // every step is within its clearance
    //           for (auto* due = &eng.multiratePlan(); !due->empty(); due = &eng.multirateCheck())
    //               for (i : *due) eng.externalForces()[i] = force over eng.multirateSteps(i)*dt;
    //       }
    //       eng.multirateStep();   // eng.multirateMoved(): the particles that moved
    //   }
    //   eng.endMultirate();

    //- The surfaces where particles may appear during a block (triangles).
    void setForeignSurfaces(const std::vector<Vec3>& a, const std::vector<Vec3>& b, const std::vector<Vec3>& c);
    //- The surfaces where particles are injected during a block
    //  (triangles), each where multirateRoomFor allows it: no coasting
    //  step keeps clear of them, and the neighbours' lines count them as
    //  they count the foreign surfaces.
    void setInjectionSurfaces(const std::vector<Vec3>& a, const std::vector<Vec3>& b, const std::vector<Vec3>& c);
    //- During a block: whether a particle of radius r inserted at x now
    //  keeps clear of every coasting particle until that one's step ends,
    //  moving at the block's speed bound (the ball of its step's reach, the
    //  margin, V times what is left of the step); if not, the id of one it
    //  may reach. Always true out of a block and without particle
    //  collisions.
    bool multirateRoomFor(const Vec3& x, double r, std::int64_t* blocking = nullptr) const;
    //- Particle i is in the middle of a long step (its position is that of
    //  the step's end).
    bool multirateCoasting(std::size_t i) const { return mr_.active && (*mr_.next)[i] > mr_.s; }
    void beginMultirate(long nFine, const MultirateBlock& block);
    //- No particle is due at this fine step: multirateStep() advances the time only.
    bool multirateIdle() const;
    //- The particles due at this fine step; multirateSteps(i): the fine
    //  steps of particle i's step, which its external force is for.
    const std::vector<std::int32_t>& multiratePlan();
    int multirateSteps(std::size_t i) const { return (*mr_.steps)[i]; }
    //- After the forces of the due particles are set: the particles whose
    //  step reached beyond its clearance with them, now shorter (their forces
    //  are needed again); empty when every step is clear.
    const std::vector<std::int32_t>& multirateCheck();
    void multirateStep();
    //- The particles that moved in the last multirateStep().
    const std::vector<std::int32_t>& multirateMoved() const { return mr_.due; }
    //- Particle i took the fine step in the last multirateStep().
    bool multirateFine(std::size_t i) const { return mr_.active && (*mr_.steps)[i] == 1 && (*mr_.next)[i] == mr_.s; }
    void endMultirate();
    bool multirateActive() const { return mr_.active; }
    //- The limits of particle i's long steps: how far it may move in one
    //  [m] and how long one may be [s] (the caller's accuracy: the gas
    //  velocity it samples, its drag response time). Only during a block.
    void setMultirateLimits(std::size_t i, double maxDistance, double maxTime)
    {
        if (!mr_.active) return;
        (*mr_.maxDist)[i] = static_cast<float>(maxDistance);
        (*mr_.maxTime)[i] = static_cast<float>(maxTime);
    }
    //- Particle-steps taken in blocks so far (a coasting step counts one).
    long multirateParticleSteps() const { return mr_.particleSteps; }
    //- The share of the owned particles that touched something in the last step.
    double contactShare() const;

    // --------------------------------------------------- wall contacts --

    //- All particle-wall contacts after the force computation of the last step.
    const std::vector<WallContact>& wallContacts() const { return contacts_; }
    //- Ids of contacts that ended during the last step.
    const std::vector<std::uint64_t>& endedWallContacts() const { return ended_; }
    //- Observers are called once per step (not owned).
    void addObserver(WallContactObserver* o);
    void removeObserver(WallContactObserver* o);

    // ----------------------------------------------------- diagnostics --

    double kineticEnergy() const;       //!< translation + rotation [J]
    //- Bytes held by the engine for its particles: all per-particle arrays,
    //  neighbour list with contact histories, wall lists, wall contacts (capacity).
    std::size_t memoryBytes() const;
    long neighbourListBuilds() const { return builds_; }
    //- Wall-clock seconds of the neighbour-list builds (sorting included).
    double neighbourListSeconds() const { return buildSeconds_; }
    double skin() const { return skin_; }
    //- Pairs of the current neighbour list (ids, each pair once).
    std::vector<std::pair<std::int64_t, std::int64_t>> neighbourPairs() const;
    //- Nonzero tangential histories of particle-particle contacts.
    std::vector<PairHistory> pairHistories() const;

    // --------------------------------------------------------- restart --

    //- Write / read the complete state (binary, same machine type). A loaded
    //  engine continues bit for bit like the saved one. Observers, warning
    //  handler are not saved.
    void save(std::ostream& os) const;
    void load(std::istream& is);

    //- Restore a saved state into an engine that has been set up anew
    //  (materials, pairs, walls, settings, gravity): the particles, their
    //  contact histories, the wall contacts and the walls' displacement come
    //  from the state; the setup is kept where it may change under them
    //  (time-step rules, settings, pair properties, wall materials and
    //  velocities, materials that no particle of the state is made of,
    //  gravity). Materials are matched by name. Refused: a material of the
    //  state's particles that is missing or whose E, nu or rho differ, and
    //  walls that are not the state's (other patches or triangles). Returns
    //  every difference; if any is refused the engine is left as it was.
    std::vector<StateDifference> restore(std::istream& is);

private:
    //- The stream's state into this engine, as saved (load)
    void read(std::istream& is);
    //- Become e, keeping what is not part of a state (hooks, registered arrays)
    void adopt(Engine&& e);

    // One neighbour of particle i (half list: each pair once, j > i) and the
    // tangential displacement of the pair (float: 12 bytes instead of 24).
    struct Neighbour
    {
        std::int32_t j;
        float xi[3];
    };
    // Candidate triangle of a particle (wall neighbour list, sorted by particle).
    struct WallPair
    {
        std::int32_t particle;
        std::int32_t tri;
    };
    struct PendingHistory
    {
        std::int32_t i, j;
        float xi[3];
    };
    //- A contact of the previous step as the matching reads it (wallForces)
    struct PrevContact
    {
        std::uint64_t contactId;
        std::int32_t particle;
        Vec3 point, normal, xi;
    };
    //- wallForces: the previous step's contacts are read in place from the
    //  front of contacts_ while the new ones are written over them (both
    //  sorted by particle); a previous contact whose slot is needed before
    //  it was read waits in prevCarry_.
    struct WallContactPass
    {
        std::size_t nOld = 0;      //!< previous contacts at the start of contacts_
        std::size_t read = 0;      //!< next previous contact in contacts_ not yet read
        std::size_t write = 0;     //!< next slot of the new contacts
        bool commit = false;       //!< false: contacts_ stays as it was (no writes)
    };
    struct Candidate
    {
        std::int32_t tri;
        TrianglePoint::Region region;
        std::int32_t group;     //!< selectWallContacts: the smooth surface it lies on
        double dist;
        Vec3 point, normal;
    };

    void ensureReady();
    void checkTimeStep();
    //- Smallest radius per material of the particles and of minRadius; vMax: the largest speed.
    std::vector<double> smallestRadii(const std::vector<double>& minRadius, double& vMax) const;
    enum class Stage { KickDrift, Kick, KickKickDrift };
    template<Stage S> void integrate();
    //- active: the particles whose pairs count (null: all)
    void computeForces(double dtHistory, bool commitWalls, const std::uint8_t* active = nullptr);
    //- set: only these particles' pairs ({particle, its first list entry}; multirate)
    void pairForces
    (
        double dtHistory, const std::vector<std::array<std::int32_t, 2>>* set = nullptr,
        const std::uint8_t* active = nullptr
    );
    // The forces of the nt touching pairs of a block (pairForces fills their
    // particles, list entries, separations and radii), in list order.
    // Hertz-Mindlin pairs without rolling resistance go through the vectorised
    // hertzMindlinBlock, the others through contactForce one by one (blockLaw
    // false: all of them).
    void pairBlockForces(PairBlock& b, std::size_t nt, double dtHistory, bool blockLaw);
    void wallForces(double dtHistory, bool commitWalls);
    //- The particle of the next previous contact (INT32_MAX: none left)
    std::int32_t nextPrevParticle(const WallContactPass& ps) const;
    PrevContact popPrevContact(WallContactPass& ps);
    //- The previous contact in slot ps.read of contacts_ (ps.read moves on)
    PrevContact prevInPlace(WallContactPass& ps) const;
    //- The new contact into the slot ps.write (commit only)
    void storeWallContact(WallContactPass& ps, const WallContact& wc, const Vec3& xi);
    //- End the previous step's contacts of the next previous contact's
    //  particle, which touches no wall now
    void endWallContactsOf(WallContactPass& ps);
    void touchingTriangles(std::int32_t p, std::size_t k0, std::size_t k1,
                           std::vector<Candidate>& cands) const;
    void selectWallContacts(std::int32_t i, std::vector<Candidate>& cands);
    void mergeSmoothSurfaces(std::vector<Candidate>& cands);
    //- Sort the grouped candidates by distance and mark (keepScratch_) the
    //  closest of each group
    void markClosestOfEachGroup(std::vector<Candidate>& cands);
    void dropNeighbourhoodContacts(std::int32_t i, std::vector<Candidate>& cands);
    //- Index in prevOfParticle_ of the previous contact that cd continues
    //  (prevOfParticle_.size(): none)
    std::size_t matchPreviousContact(const Candidate& cd, double rp);
    void addWallContact(std::int32_t p, const Candidate& cd, std::size_t prev, double dtHistory,
                        WallContactPass& ps);
    void rebuild();
    CellGrid buildGrid();
    void buildPairList(const CellGrid& grid, const std::vector<std::int32_t>& cellOf,
                       const std::vector<std::int32_t>& cellStart, const std::vector<std::int32_t>& order);
    void storePairListByParticle(const std::vector<std::int32_t>& order);
    void storeBuildPositions(const Vec3& lo);
    void restoreHistories();
    void extractHistories();
    void sortParticles(const CellGrid& grid);
    void buildWallList(const CellGrid& grid, const std::vector<std::int32_t>& cellStart,
        const std::vector<std::int32_t>& order);
    void invalidate();
    void notifyObservers();
    std::size_t appendOwned();
    [[noreturn]] void overlapTrouble(std::int32_t i, std::int32_t j, double delta, bool wall) const;
    [[noreturn]] void numericalTrouble(std::size_t i) const;
    void resizeParticles(std::size_t n);
    //- f(a) for every per-particle array (own and registered; EngineInternal.hpp).
    template<class Self, class F> static void forEachParticleArray(Self& self, F&& f);

    EngineSettings settings_;
    MaterialTable materials_;
    WallMesh walls_;
    Vec3 gravity_ = Vec3::Zero();
    std::function<void(const std::string&)> warn_;

    // Per-particle arrays.
    std::vector<Vec3> x_, v_, w_, f_, t_, fExt_, tExt_;
    std::vector<double> r_, invMass_;
    std::vector<std::int64_t> id_;
    std::vector<std::uint16_t> mat_;
    std::vector<std::array<float, 3>> xBuild_;  //!< position at the last build, minus origin
    std::vector<std::uint16_t> nbCount_;        //!< neighbours of each particle
    std::vector<std::unique_ptr<ParticleArrayBase>> arrays_;   //!< the callers' (addParticleArray)
    std::function<void(const std::vector<std::int32_t>&)> reorderHook_;
    const ParticleArray<std::int32_t>* sortKey_ = nullptr;

    // Neighbour lists.
    std::vector<Neighbour> nb_;
    std::vector<WallPair> wallList_;
    std::vector<PendingHistory> pending_;       //!< histories while the list is invalid
    std::vector<PairHistory> pendingById_;      //!< histories by id (ghosts, moved particles)
    bool listValid_ = false;
    //- fExt_ and tExt_ exist (externalForces() or externalTorques() was called)
    bool external_ = false;
    void enableExternal();
    Vec3 extForce(std::size_t i) const { return external_ ? fExt_[i] : Vec3::Zero(); }
    Vec3 extTorque(std::size_t i) const { return external_ ? tExt_[i] : Vec3::Zero(); }
    Vec3 buildOrigin_ = Vec3::Zero();
    std::vector<Vec3> wallDispAtBuild_;         //!< per patch
    double skin_ = 0;
    double maxDisp2_ = 0;                       //!< max |x - xBuild|^2 since build
    double buildTolerance_ = 0;                 //!< float rounding bound of xBuild
    long builds_ = 0;
    double buildSeconds_ = 0;                   //!< diagnostic, not restarted

    // Wall contacts of the last step (sorted by particle), their histories.
    std::vector<WallContact> contacts_;
    std::vector<Vec3> contactXi_;
    std::vector<PrevContact> prevOfParticle_;   //!< wallForces: the particle's previous contacts
    std::vector<PrevContact> prevCarry_;        //!< wallForces: previous contacts displaced, unread
    std::size_t carryHead_ = 0;                 //!< first unread entry of prevCarry_
    std::vector<std::uint64_t> ended_, pendingEnded_;
    std::vector<Candidate> candScratch_;
    std::vector<char> keepScratch_, matchedScratch_;
    std::uint64_t nextContactId_ = 1;
    std::vector<WallContactObserver*> observers_;

    // Time.
    double dt_ = 0;
    double time_ = 0;
    long stepCount_ = 0;
    bool dtChecked_ = false;
    bool forcesValid_ = false;
    bool forcesZeroed_ = false;                 //!< f_, t_ zeroed by the fused pass
    std::int64_t nextId_ = 0;
    std::int64_t idStride_ = 1;

    // Ghosts.
    std::size_t nOwned_ = 0;
    std::function<void()> beforeForces_;

    // Multirate stepping (EngineMultirate.cpp, MultirateState.hpp).
    using Multirate = MultirateState;
    Multirate mr_;
    //- What one choice of a particle's step found beyond the bounds by
    //  distance: the largest level its neighbours' lines allow (k, -1 not
    //  yet asked), and how long its own path keeps clear of the walls
    //  (wallTime, < 0 not yet asked), both for steps up to 2^top fine steps
    //  under the acceleration accel
    struct RelativeBound
    {
        int k, top;
        double accel;
        double wallTime = -1;
    };
    bool clearOf(std::size_t i, double reach, double H, int level, RelativeBound& rel);
    bool relativeClear(std::size_t i, int level, RelativeBound& rel);
    bool sweptClear(std::size_t i, double H, RelativeBound& rel);
    SphereLines snapshotLines();
    //- Clearance k (0 walls, 1 foreign surfaces, 2 particles) of particle i afresh
    void queryClearance(std::size_t i, int k);
    void refreshSnapshot();
    //- The neighbour and wall lists of the fine particles alone (few: pairs
    //  by brute force, walls from the clearance grid)
    void rebuildFine(const std::vector<std::int32_t>& fine);
    int chooseSteps(std::size_t i, int kMax, double accel);
    [[noreturn]] void speedTrouble(std::size_t i) const;
    [[noreturn]] void accelTrouble(std::size_t i, double a) const;
};

template<class T>
ParticleArray<T>& Engine::addParticleArray(const std::string& name, const T& initial)
{
    for (const auto& a : arrays_)
    {
        if (a->name() == name)
            detail::fail("addParticleArray: a particle array named '", name,
                "' is registered already (each name once)");
    }
    auto a = std::make_unique<ParticleArray<T>>(name, initial, x_.size());
    ParticleArray<T>& added = *a;
    arrays_.push_back(std::move(a));
    return added;
}

} // namespace dem
