/*---------------------------------------------------------------------------*\
    demErosionFoam: CFD-DEM solver for wall erosion by solid particles.
    License: GNU General Public License v3 or later (see COPYING).

Class
    Foam::sizeDistributions::massRosinRammler

Description
    OpenFOAM v1912's massRosinRammler: the number distribution whose
    mass distribution is Rosin-Rammler (size d, spread n), drawn again while
    outside [minValue, maxValue]
        minValue    [m], > 0
        maxValue    [m], >= minValue
        d           [m], > 0
        n           > 0

\*---------------------------------------------------------------------------*/

#ifndef sizeDistributions_massRosinRammler_H
#define sizeDistributions_massRosinRammler_H

#include "sizeDistribution.H"
#include "particleSizes/SizeDistributions.hpp"

namespace Foam
{
namespace sizeDistributions
{

class massRosinRammler
:
    public sizeDistributionLaw<sizes::MassRosinRammler>
{
    static sizes::MassRosinRammler read(const dictionary& coeffs);

public:

    TypeName("massRosinRammler");

    explicit massRosinRammler(const dictionary& coeffs);
};

} // End namespace sizeDistributions
} // End namespace Foam

#endif
