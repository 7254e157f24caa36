/*---------------------------------------------------------------------------*\
    demErosionFoam: CFD-DEM solver for wall erosion by solid particles.
    License: GNU General Public License v3 or later (see COPYING).

Class
    Foam::sizeDistributions::fixedValue

Description
    One diameter (OpenFOAM v1912's fixedValue):
        value       [m], > 0

\*---------------------------------------------------------------------------*/

#ifndef sizeDistributions_fixedValue_H
#define sizeDistributions_fixedValue_H

#include "sizeDistribution.H"
#include "particleSizes/SizeDistributions.hpp"

namespace Foam
{
namespace sizeDistributions
{

class fixedValue
:
    public sizeDistributionLaw<sizes::FixedValue>
{
    static sizes::FixedValue read(const dictionary& coeffs);

public:

    TypeName("fixedValue");

    explicit fixedValue(const dictionary& coeffs);
};

} // End namespace sizeDistributions
} // End namespace Foam

#endif
