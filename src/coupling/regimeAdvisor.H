/*---------------------------------------------------------------------------*\
    demErosionFoam: CFD-DEM solver for wall erosion by solid particles.
    License: GNU General Public License v3 or later (see COPYING).

Namespace
    Foam::regimeAdvisor

Description
    The regime of a case, from its dictionaries and its mesh, and the
    models it needs (demErosionFoam -advise; doc/advisor.md): the particles'
    response time and Stokes number, the mass loading, the solid volume
    fraction, the collision time against the residence time, the particle
    size against the cells, the DEM step against the CFD step and the
    expected particle-steps and run time; then the coupling mode, the
    collisions, the stiffness, the steps per contact and the stepping it
    recommends, each with its reason, and warnings where the case models
    more than its scene needs or less.

\*---------------------------------------------------------------------------*/

#ifndef regimeAdvisor_H
#define regimeAdvisor_H

#include "fvMesh.H"
#include "volFields.H"
#include "demSettings.H"

namespace Foam
{
namespace regimeAdvisor
{

//- Print the regime and the recommendations (master only). rhoF [kg/m3]
//  and nuF [m2/s] are the carrier's; U its velocity at the start time.
void advise
(
    const fvMesh& mesh,
    const demSettings& settings,
    const volVectorField& U,
    scalar rhoF,
    scalar nuF
);

} // End namespace regimeAdvisor
} // End namespace Foam

#endif
