/*---------------------------------------------------------------------------*\
    demErosionFoam: CFD-DEM solver for wall erosion by solid particles.
    License: GNU General Public License v3 or later (see COPYING).

Class
    Foam::sizeDistributions::truncatedRosinRammler

Description
    The Rosin-Rammler law of the flat syntax (type RosinRammler):
    F(x) = 1 - exp(-(x/d)^n) truncated to [minValue, maxValue] (not shifted)
        d           [m], > 0
        n           > 0
        minValue    [m], > 0
        maxValue    [m], >= minValue

\*---------------------------------------------------------------------------*/

#ifndef sizeDistributions_truncatedRosinRammler_H
#define sizeDistributions_truncatedRosinRammler_H

#include "sizeDistribution.H"
#include "particleSizes/SizeDistributions.hpp"

namespace Foam
{
namespace sizeDistributions
{

class truncatedRosinRammler
:
    public sizeDistributionLaw<sizes::TruncatedRosinRammler>
{
    static sizes::TruncatedRosinRammler read(const dictionary& coeffs);

public:

    TypeName("truncatedRosinRammler");

    explicit truncatedRosinRammler(const dictionary& coeffs);
};

} // End namespace sizeDistributions
} // End namespace Foam

#endif
