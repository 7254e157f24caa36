/*---------------------------------------------------------------------------*\
    demErosionFoam: CFD-DEM solver for wall erosion by solid particles.
    License: GNU General Public License v3 or later (see COPYING).

Class
    Foam::erosionModels::SIEM

Description
    Shear impact energy model (doc/physics.md, section 3): the tangential contact
    energy of every wall contact, accumulated each DEM step, over the wall's
    plastic flow pressure (times lambda). No coefficients (lambda and the
    plastic flow pressure belong to the wall material).

\*---------------------------------------------------------------------------*/

#ifndef erosionModels_SIEM_H
#define erosionModels_SIEM_H

#include "erosionModel.H"

namespace Foam
{
namespace erosionModels
{

class SIEM
:
    public erosionModel
{
public:

    TypeName("SIEM");

    explicit SIEM(const dictionary& coeffs);

    virtual void enable(::erosion::Models& models) const;
};

} // End namespace erosionModels
} // End namespace Foam

#endif
