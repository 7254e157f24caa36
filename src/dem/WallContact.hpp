// The record of one particle-wall contact at one DEM step, handed to observers
// (erosion models, post-processing) after the contact forces of the step are known.
// The engine knows nothing about erosion; observers know nothing about contact laws.
#pragma once

#include <Eigen/Core>

#include <cstdint>

namespace dem {

using Vec3 = Eigen::Vector3d;

struct WallContact
{
    //- Unique id of this contact over its whole life (first touch to separation).
    //  A contact that moves from face to face of one smooth surface keeps its id.
    std::uint64_t contactId;

    //- Index of the particle in the engine's arrays at this step, and its
    //  persistent id (stable across removal, reordering and restart).
    std::int32_t particle;
    std::int64_t particleId;

    //- Wall patch index and face index within that patch under the contact point.
    std::int32_t patch;
    std::int32_t face;

    //- Contact point on the wall [m] and unit normal from the wall towards the particle.
    Vec3 point;
    Vec3 normal;

    //- Normal and tangential contact force acting on the particle [N]
    //  (forceNormal is parallel to normal, forceTangential perpendicular to it).
    Vec3 forceNormal;
    Vec3 forceTangential;

    //- Velocity of the particle's contact point relative to the wall [m/s]
    //  (translation + rotation - wall velocity), full vector.
    Vec3 relVelocity;

    //- Velocity of the particle's centre relative to the wall [m/s]
    //  (translation - wall velocity): the impact velocity of Finnie's model
    //  as Finnie and its peers take it (erosion's FinnieVelocity::centre).
    Vec3 centreVelocity;

    //- Overlap [m], particle radius [m] and mass [kg].
    double overlap;
    double radius;
    double mass;

    //- True at the first step of the contact (approach velocity = relVelocity).
    bool isNew;
};

//- Observers of wall contacts are called once per DEM step with all wall
//  contacts alive after the force computation of that step, and with the ids of
//  the contacts that ended during the step (separation), so that per-impingement
//  sums can be closed.
class WallContactObserver
{
public:
    virtual ~WallContactObserver() = default;

    //- dt: the DEM step [s]. contacts: n records. ended: ids of contacts that
    //  existed in the previous step and no longer exist.
    virtual void observe
    (
        double dt,
        const WallContact* contacts, std::size_t n,
        const std::uint64_t* ended, std::size_t nEnded
    ) = 0;
};

} // namespace dem
