/*---------------------------------------------------------------------------*\
    demErosionFoam: CFD-DEM solver for wall erosion by solid particles.
    License: GNU General Public License v3 or later (see COPYING).

Class
    Foam::erosionModels::Finnie

Description
    Finnie's first-impact model (doc/physics.md, section 2), evaluated at the
    step a particle-wall contact starts. No coefficients (the plastic flow
    pressure belongs to the wall material, K = 1/mu to the material pair).

\*---------------------------------------------------------------------------*/

#ifndef erosionModels_Finnie_H
#define erosionModels_Finnie_H

#include "erosionModel.H"

namespace Foam
{
namespace erosionModels
{

class Finnie
:
    public erosionModel
{
public:

    TypeName("Finnie");

    explicit Finnie(const dictionary& coeffs);

    virtual void enable(::erosion::Models& models) const;
};

} // End namespace erosionModels
} // End namespace Foam

#endif
