/*---------------------------------------------------------------------------*\
    demErosionFoam: CFD-DEM solver for wall erosion by solid particles.
    License: GNU General Public License v3 or later (see COPYING).

Class
    Foam::sizeDistributions::truncatedNormal

Description
    The normal law of the flat syntax (type normal): mean expectation,
    standard deviation standardDeviation, drawn again while outside
    [minValue, maxValue]
        expectation       [m], > 0
        standardDeviation [m], >= 0
        minValue          [m], > 0
        maxValue          [m], >= minValue

\*---------------------------------------------------------------------------*/

#ifndef sizeDistributions_truncatedNormal_H
#define sizeDistributions_truncatedNormal_H

#include "sizeDistribution.H"
#include "particleSizes/SizeDistributions.hpp"

namespace Foam
{
namespace sizeDistributions
{

class truncatedNormal
:
    public sizeDistributionLaw<sizes::TruncatedNormal>
{
    static sizes::TruncatedNormal read(const dictionary& coeffs);

public:

    TypeName("truncatedNormal");

    explicit truncatedNormal(const dictionary& coeffs);
};

} // End namespace sizeDistributions
} // End namespace Foam

#endif
