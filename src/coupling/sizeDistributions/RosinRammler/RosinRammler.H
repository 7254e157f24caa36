/*---------------------------------------------------------------------------*\
    demErosionFoam: CFD-DEM solver for wall erosion by solid particles.
    License: GNU General Public License v3 or later (see COPYING).

Class
    Foam::sizeDistributions::RosinRammler

Description
    OpenFOAM v1912's RosinRammler: a Weibull law of size d and spread n
    shifted by minValue and cut at maxValue,
    x = minValue + d (-ln(1 - u K))^(1/n), K = 1 - exp(-((maxValue - minValue)/d)^n)
        minValue    [m], > 0
        maxValue    [m], >= minValue
        d           [m], > 0
        n           > 0

\*---------------------------------------------------------------------------*/

#ifndef sizeDistributions_RosinRammler_H
#define sizeDistributions_RosinRammler_H

#include "sizeDistribution.H"
#include "particleSizes/SizeDistributions.hpp"

namespace Foam
{
namespace sizeDistributions
{

class RosinRammler
:
    public sizeDistributionLaw<sizes::RosinRammler>
{
    static sizes::RosinRammler read(const dictionary& coeffs);

public:

    TypeName("RosinRammler");

    explicit RosinRammler(const dictionary& coeffs);
};

} // End namespace sizeDistributions
} // End namespace Foam

#endif
