/*---------------------------------------------------------------------------*\
    demErosionFoam: CFD-DEM solver for wall erosion by solid particles.
    License: GNU General Public License v3 or later (see COPYING).

Class
    Foam::sizeDistributions::normal

Description
    Truncated normal law, OpenFOAM v1912's normal (same keywords, same
    sampler, src/particleSizes/SizeDistributions.hpp):
        expectation [m]
        variance    [m], > 0: as in v1912 a width, the standard deviation of
                    the untruncated law being variance/sqrt(2)
        minValue    [m], > 0
        maxValue    [m], >= minValue

\*---------------------------------------------------------------------------*/

#ifndef sizeDistributions_normal_H
#define sizeDistributions_normal_H

#include "sizeDistribution.H"
#include "particleSizes/SizeDistributions.hpp"

namespace Foam
{
namespace sizeDistributions
{

class normal
:
    public sizeDistributionLaw<sizes::Normal>
{
    static sizes::Normal read(const dictionary& coeffs);

public:

    TypeName("normal");

    explicit normal(const dictionary& coeffs);
};

} // End namespace sizeDistributions
} // End namespace Foam

#endif
