/*---------------------------------------------------------------------------*\
    demErosionFoam: CFD-DEM solver for wall erosion by solid particles.
    License: GNU General Public License v3 or later (see COPYING).

Class
    Foam::contactModels::HertzMindlin

Description
    Hertz-Mindlin no-slip (physics 1.2), the default: its stiffness comes from
    the materials' Young's moduli and Poisson ratios, so it reads no keyword
    of its own.

\*---------------------------------------------------------------------------*/

#ifndef contactModels_HertzMindlin_H
#define contactModels_HertzMindlin_H

#include "contactModel.H"

namespace Foam
{
namespace contactModels
{

class HertzMindlin
:
    public contactModel
{
public:

    TypeName("HertzMindlin");

    explicit HertzMindlin(const dictionary& pairDict);

    virtual void set(dem::PairProperties& p) const;
};

} // End namespace contactModels
} // End namespace Foam

#endif
