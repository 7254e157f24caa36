/*---------------------------------------------------------------------------*\
    demErosionFoam: CFD-DEM solver for wall erosion by solid particles.
    License: GNU General Public License v3 or later (see COPYING).

Class
    Foam::sizeDistributions::general

Description
    OpenFOAM v1912's general: a tabulated density, linear between its
    points (v1912 has no 'cumulative' switch: y is always the density)
        distribution ((x0 y0) (x1 y1) ...);   // x [m] > 0 increasing, y >= 0

\*---------------------------------------------------------------------------*/

#ifndef sizeDistributions_general_H
#define sizeDistributions_general_H

#include "sizeDistribution.H"
#include "particleSizes/SizeDistributions.hpp"

namespace Foam
{
namespace sizeDistributions
{

class general
:
    public sizeDistributionLaw<sizes::General>
{
    static sizes::General read(const dictionary& coeffs);

public:

    TypeName("general");

    explicit general(const dictionary& coeffs);
};

} // End namespace sizeDistributions
} // End namespace Foam

#endif
